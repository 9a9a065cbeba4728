#include "firmware/services/service_params.hpp"

#include <type_traits>

#include "core/crtp/param.hpp"

namespace ns::fw {
namespace {

static_assert(std::is_standard_layout_v<ServiceParams>, "offsetof needs a standard layout");

using namespace crtp::param_type;

#define NS_SP(group, name, type, lo, hi, field) \
    { group, name, type, lo, hi, offsetof(ServiceParams, field) }

constexpr ServiceParamDescriptor kServiceParams[] = {
    NS_SP("hlCommander", "groupmask", kUint8, 0.0f, 255.0f, hl_groupmask),
    NS_SP("hlCommander", "vtoff", kFloat, 0.01f, 5.0f, hl_vtoff_m_s),
    NS_SP("hlCommander", "vland", kFloat, 0.01f, 5.0f, hl_vland_m_s),
    NS_SP("cmdrWdt", "holdTmo", kFloat, 0.05f, 10.0f, wdt_hold_s),
    NS_SP("cmdrWdt", "landTmo", kFloat, 0.1f, 60.0f, wdt_land_s),
    NS_SP("cmdrWdt", "hlLink", kUint8, 0.0f, 1.0f, wdt_hl_link),
    NS_SP("cmdrWdt", "attDrag", kFloat, 0.0f, 20.0f, att_ref_drag_1_s),
    NS_SP("stabilizer", "stop", kUint8, 0.0f, 255.0f, stab_stop),
    NS_SP("locSrv", "extPosStdDev", kFloat, 0.0f, 10.0f, ext_pos_std_m),
    NS_SP("locSrv", "extQuatStdDev", kFloat, 0.0f, 10.0f, ext_quat_std),
    NS_SP("commander", "enHighLevel", kUint8, 0.0f, 1.0f, en_high_level),
    NS_SP("pm", "lowVoltage", kFloat, 2.5f, 4.5f, pm_low_v),
    NS_SP("pm", "criticalLowVoltage", kFloat, 2.5f, 4.5f, pm_critical_v),
};

#undef NS_SP

constexpr std::size_t kCount = sizeof(kServiceParams) / sizeof(kServiceParams[0]);

}  // namespace

std::size_t serviceParamCount() {
    return kCount;
}

const ServiceParamDescriptor& serviceParamAt(std::size_t index) {
    return kServiceParams[index];
}

}  // namespace ns::fw
