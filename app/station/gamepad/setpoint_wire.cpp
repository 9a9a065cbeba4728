#include "app/station/gamepad/setpoint_wire.hpp"

#include "core/math/quaternion.hpp"

namespace ns::station {

std::optional<ns::crtp::Packet> encodeFullStateSetpoint(const ns::Setpoint& sp) {
    ns::crtp::FullState m;
    for (int i = 0; i < 3; ++i) {
        m.position_m[i] = sp.position_m[i];
        m.velocity_m_s[i] = sp.velocity_m_s[i];
        m.accel_m_s2[i] = sp.accel_m_s2[i];
    }
    m.attitude = ns::crtp::fromQuat(ns::quatFromYaw(sp.yaw_rad));
    m.rate_rad_s = {0.0f, 0.0f, sp.yaw_rate_rad_s};
    return ns::crtp::encodeFullState(m);
}

ns::crtp::Packet encodePositionSetpoint(const ns::Setpoint& sp) {
    ns::crtp::PositionSetpoint m;
    m.x_m = sp.position_m.x();
    m.y_m = sp.position_m.y();
    m.z_m = sp.position_m.z();
    m.yaw_deg = ns::radToDeg(sp.yaw_rad);
    return ns::crtp::encodePositionSetpoint(m);
}

std::optional<ns::Setpoint> decodeFullStateSetpoint(const ns::crtp::Packet& p) {
    const auto d = ns::crtp::decodeFullState(p);
    if (!d) {
        return std::nullopt;
    }
    ns::Setpoint sp;
    for (int i = 0; i < 3; ++i) {
        sp.position_m[i] = d->position_m[i];
        sp.velocity_m_s[i] = d->velocity_m_s[i];
        sp.accel_m_s2[i] = d->accel_m_s2[i];
    }
    sp.yaw_rad = ns::quatToEuler(ns::crtp::toQuat(d->attitude)).z();
    sp.yaw_rate_rad_s = d->rate_rad_s[2];
    return sp;
}

}  // namespace ns::station
