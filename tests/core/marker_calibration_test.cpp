#include "core/calib/marker_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

Quat horizontalAxis(float angle_deg, float azimuth_deg) {
    const float az = degToRad(azimuth_deg);
    return Quat(Eigen::AngleAxisf(degToRad(angle_deg), Vec3(std::cos(az), std::sin(az), 0.0f)));
}

TEST(MarkerCalibration, ComposesBodyFixedCorrection) {
    // q_bv = q_mv * q_bm: a body vector goes to marker coordinates, then into the mocap frame.
    const Quat q_bm = horizontalAxis(2.0f, 10.0f);
    const Quat q_bv = eulerToQuat(0.1f, -0.2f, 1.3f);
    const Quat q_mv = q_bv * q_bm.conjugate();
    EXPECT_LT(quatToRotationVector(applyMarkerCalibration(q_mv, q_bm).conjugate() * q_bv).norm(),
              1e-5f);
}

TEST(MarkerCalibration, IdentityCalibrationIsTheMarkerAttitude) {
    const Quat q_mv = eulerToQuat(0.3f, 0.2f, -0.4f);
    EXPECT_TRUE(applyMarkerCalibration(q_mv, Quat::Identity()).isApprox(q_mv));
}

}  // namespace
}  // namespace ns
