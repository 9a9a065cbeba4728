#pragma once
// A manual-mode setpoint as the station puts it on the air (port 7, generic setpoints). Full
// state is the paper's waypoint (position, velocity, acceleration) plus heading and yaw rate;
// the position-only form is for firmware without full-state support.
#include <optional>

#include "core/crtp/setpoint_generic.hpp"
#include "core/flight/messages.hpp"

namespace ns::station {

// nullopt when a field does not fit the wire's int16 fixed point (|x| > 32.767 in its unit).
std::optional<ns::crtp::Packet> encodeFullStateSetpoint(const ns::Setpoint& sp);
ns::crtp::Packet encodePositionSetpoint(const ns::Setpoint& sp);

// The inverse of encodeFullStateSetpoint (yaw from the quaternion), for tests and the recorder.
std::optional<ns::Setpoint> decodeFullStateSetpoint(const ns::crtp::Packet& p);

}  // namespace ns::station
