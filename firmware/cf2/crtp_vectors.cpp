#include "firmware/cf2/crtp_vectors.hpp"

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/param.hpp"
#include "core/crtp/setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"

namespace ns::cf2::vectors {
namespace {

struct DecodedValues {
    float* v;
    int n = 0;
    void operator()(float x) { v[n++] = x; }
    void quat(const crtp::WireQuat& q) {
        (*this)(q.x);
        (*this)(q.y);
        (*this)(q.z);
        (*this)(q.w);
    }
    template <std::size_t N>
    void arr(const std::array<float, N>& a) {
        for (float x : a) {
            (*this)(x);
        }
    }
};

template <class T, class Fields>
int emit(const crtp::Decoded<T>& d, float* values, Fields fields) {
    DecodedValues o{values};
    o(static_cast<float>(d.error));
    if (d.ok()) {
        fields(o, d.value);
    }
    return o.n;
}

}  // namespace

int decodeToValues(CrtpDecoder decoder, const crtp::Packet& p, float* values) {
    using namespace crtp;
    switch (decoder) {
        case CrtpDecoder::Rpyt:
            return emit(decodeRpyt(p), values, [](DecodedValues& o, const Rpyt& m) {
                o(m.roll);
                o(m.pitch);
                o(m.yaw);
                o(static_cast<float>(m.thrust));
            });
        case CrtpDecoder::Stop:
            return emit(decodeStopSetpoint(p), values, [](DecodedValues&, const Empty&) {});
        case CrtpDecoder::VelocityWorld:
            return emit(decodeVelocityWorld(p), values,
                        [](DecodedValues& o, const VelocityWorld& m) {
                            o(m.vx_m_s);
                            o(m.vy_m_s);
                            o(m.vz_m_s);
                            o(m.yaw_rate_deg_s);
                        });
        case CrtpDecoder::ZDistance:
            return emit(decodeZDistance(p), values, [](DecodedValues& o, const ZDistance& m) {
                o(m.roll_deg);
                o(m.pitch_deg);
                o(m.yaw_rate_deg_s);
                o(m.z_m);
            });
        case CrtpDecoder::Hover:
            return emit(decodeHover(p), values, [](DecodedValues& o, const Hover& m) {
                o(m.vx_m_s);
                o(m.vy_m_s);
                o(m.yaw_rate_deg_s);
                o(m.z_m);
            });
        case CrtpDecoder::FullState:
            return emit(decodeFullState(p), values, [](DecodedValues& o, const FullState& m) {
                o.arr(m.position_m);
                o.arr(m.velocity_m_s);
                o.arr(m.accel_m_s2);
                o.quat(m.attitude);
                o.arr(m.rate_rad_s);
            });
        case CrtpDecoder::Position:
            return emit(decodePositionSetpoint(p), values,
                        [](DecodedValues& o, const PositionSetpoint& m) {
                            o(m.x_m);
                            o(m.y_m);
                            o(m.z_m);
                            o(m.yaw_deg);
                        });
        case CrtpDecoder::Manual:
            return emit(decodeManualSetpoint(p), values,
                        [](DecodedValues& o, const ManualSetpoint& m) {
                            o(m.roll);
                            o(m.pitch);
                            o(m.yaw_rate_deg_s);
                            o(static_cast<float>(m.thrust));
                            o(m.rate ? 1.0f : 0.0f);
                        });
        case CrtpDecoder::ExtPosition:
            return emit(decodeExtPosition(p), values, [](DecodedValues& o, const ExtPosition& m) {
                o(m.x_m);
                o(m.y_m);
                o(m.z_m);
            });
        case CrtpDecoder::ExtPose:
            return emit(decodeExtPose(p), values, [](DecodedValues& o, const ExtPose& m) {
                o(m.x_m);
                o(m.y_m);
                o(m.z_m);
                o.quat(m.q);
            });
        case CrtpDecoder::PackedPositions:
            return emit(decodePackedPositions(p), values,
                        [](DecodedValues& o, const PackedPositions& m) {
                            o(static_cast<float>(m.count));
                            for (std::uint8_t i = 0; i < m.count; ++i) {
                                const PackedPosition& it = m.items[i];
                                o(static_cast<float>(it.id));
                                o(it.x_m);
                                o(it.y_m);
                                o(it.z_m);
                            }
                        });
        case CrtpDecoder::PackedPoses:
            return emit(decodePackedPoses(p), values, [](DecodedValues& o, const PackedPoses& m) {
                o(static_cast<float>(m.count));
                for (std::uint8_t i = 0; i < m.count; ++i) {
                    const PackedPose& it = m.items[i];
                    o(static_cast<float>(it.id));
                    o(it.x_m);
                    o(it.y_m);
                    o(it.z_m);
                    o.quat(it.q);
                }
            });
        case CrtpDecoder::HlTakeoff2:
        case CrtpDecoder::HlLand2: {
            const auto d =
                decoder == CrtpDecoder::HlTakeoff2 ? decodeHlTakeoff2(p) : decodeHlLand2(p);
            return emit(d, values, [](DecodedValues& o, const HlTakeoffLand2& m) {
                o(static_cast<float>(m.group_mask));
                o(m.height_m);
                o(m.yaw_rad);
                o(m.use_current_yaw ? 1.0f : 0.0f);
                o(m.duration_s);
            });
        }
        case CrtpDecoder::HlGoTo2:
            return emit(decodeHlGoTo2(p), values, [](DecodedValues& o, const HlGoTo& m) {
                o(static_cast<float>(m.group_mask));
                o(m.relative ? 1.0f : 0.0f);
                o(m.linear ? 1.0f : 0.0f);
                o(m.x_m);
                o(m.y_m);
                o(m.z_m);
                o(m.yaw_rad);
                o(m.duration_s);
            });
        case CrtpDecoder::ParamWrite:
            return emit(decodeParamWrite(p), values, [](DecodedValues& o, const ParamWrite& m) {
                o(static_cast<float>(m.id));
                o(static_cast<float>(m.value.size));
                for (std::uint8_t i = 0; i < m.value.size; ++i) {
                    o(static_cast<float>(m.value.bytes[i]));
                }
            });
        case CrtpDecoder::Count:
            break;
    }
    values[0] = -1.0f;
    return 1;
}

}  // namespace ns::cf2::vectors
