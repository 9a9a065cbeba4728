#pragma once
// Formations: target points for a set of vehicles (grid, circle, line) and which vehicle goes
// to which point. The assignment minimises the sum of squared travel distances (Hungarian
// method): for vehicles that start and end at least 2·r apart and move along straight lines at
// the same time, that assignment keeps them 2·r apart all the way (Turpin et al., "CAPT",
// 2014) — the separation check still has the last word.
#include <cstddef>
#include <span>
#include <vector>

#include "core/math/types.hpp"

namespace ns::station {

enum class FormationShape : uint8_t { Grid, Circle, Line };

struct FormationSpec {
    FormationShape shape = FormationShape::Grid;
    ns::Vec3 center_m = ns::Vec3(0.0f, 0.0f, 1.0f);  // z is the flight height
    float spacing_m = 0.5f;     // grid and line pitch; the circle's minimum neighbour distance
    float radius_m = 0.0f;      // circle; 0: as small as `spacing_m` allows
    float rotation_rad = 0.0f;  // about z through the centre
};

const char* toString(FormationShape s);

std::vector<ns::Vec3> formationTargets(const FormationSpec& spec, std::size_t count);

// result[i] = index of the target vehicle i flies to (a permutation).
std::vector<std::size_t> assignTargets(std::span<const ns::Vec3> starts,
                                       std::span<const ns::Vec3> targets);

}  // namespace ns::station
