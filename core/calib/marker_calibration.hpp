#pragma once
// Applying the marker calibration q_bm (paper section 3.3, fig. 9). The paper writes
// q_bv = q_bm ⊗ q_mv with an ⊗ that chains frames left to right (first B→M, then M→I_V). In our
// convention (q_xy rotates x-frame vectors into y, Hamilton product, Eigen) the same thing is
// q_bv = q_mv * q_bm: q_bm is a body-fixed rotation taking body coordinates to marker coordinates.
// Keep the composition here so every caller gets the order right.
#include "core/math/types.hpp"

namespace ns {

// Body attitude in the mocap frame from the marker attitude the mocap reports.
inline Quat applyMarkerCalibration(const Quat& q_mv, const Quat& q_bm) {
    return (q_mv * q_bm).normalized();
}

}  // namespace ns
