// wrong/ex08_cos_not_power: returns cos α instead of cos^n α
// (derived from solutions/ex08_spot_factor.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 08: Spot factor (docs/equations.md#e7).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The spot light's falloff (E7):
///
///     spot = 0                  if cos α < cos Θ      (outside the cone)
///          = max(0, cos α)^n    otherwise             (pow(0, 0) = 1)
///     cos α = axis · (−l)
///
/// axis      unit, the direction the spot shines (from the light into the scene)
/// l         unit, from the surface point TOWARD the light; the light travels along −l, so α is the
///           angle between the axis and −l
/// cutoffDeg Θ in degrees, in (0, 180]: the angle from the axis to the edge of the cone
/// exponent  n ≥ 0
///
/// Edge cases: straight along the axis gives 1; Θ = 180° lights every direction (nothing is outside),
/// so with n = 0 the spot is a point light (1 everywhere, even straight behind it); n = 0 gives a
/// hard-edged cone of constant 1. std::cos takes radians.
float spotFactor(Vec3 axis, Vec3 l, float cutoffDeg, float exponent) {
    const float cosAlpha = glm::dot(axis, -l);
    if (cutoffDeg < 180.0f && cosAlpha < std::cos(glm::radians(cutoffDeg))) return 0.0f;
    return std::max(0.0f, cosAlpha);
}

}  // namespace lightlab::exercise
