#pragma once
// State of charge of the Crazyflie's 1S LiPo from its resting voltage, for the operator's
// "3.92 V · 78 %". The curve is the rest-voltage table the simulator's battery uses
// (app/sim/serve_battery.cpp, BatteryModel::openCircuitVoltage: the inverse of the Crazyflie
// firmware's battery level table, 3.00 V empty and 4.20 V full), inverted by linear
// interpolation. Under load the cell sags by a few hundred mV (docs/core-api.md, "Vehicle model
// facts"), so a flying vehicle reads low: the percentage is a guide, the voltage the measurement.

namespace ns::crazyflie {

inline constexpr int kLipoCurvePoints = 9;
inline constexpr float kLipoCharge[kLipoCurvePoints] = {0.0f,  0.05f, 0.15f, 0.30f, 0.45f,
                                                        0.60f, 0.75f, 0.90f, 1.0f};
inline constexpr float kLipoRest_V[kLipoCurvePoints] = {3.00f, 3.50f, 3.68f, 3.74f, 3.80f,
                                                        3.90f, 4.00f, 4.10f, 4.20f};

// Charge fraction 0..1 at a resting cell voltage (clamped outside 3.00 .. 4.20 V).
constexpr float lipoChargeFromVoltage(float volts_V) {
    if (!(volts_V > kLipoRest_V[0])) {
        return 0.0f;  // also NaN
    }
    for (int i = 1; i < kLipoCurvePoints; ++i) {
        if (volts_V <= kLipoRest_V[i]) {
            const float f = (volts_V - kLipoRest_V[i - 1]) / (kLipoRest_V[i] - kLipoRest_V[i - 1]);
            return kLipoCharge[i - 1] + f * (kLipoCharge[i] - kLipoCharge[i - 1]);
        }
    }
    return 1.0f;
}

}  // namespace ns::crazyflie
