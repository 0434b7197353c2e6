// wrong/ex07_only_quadratic: attenuation 1 / (kq d²): kc and kl left out
// (derived from solutions/ex07_point_light.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 07: Point light: l and attenuation (docs/equations.md#e3).
// Reference solution: the same file as exercises/ with the function answered.
#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// A point light at a surface point x (E3 and E6), with distance attenuation:
///
///     d           = |lightPosition − x|
///     l           = (lightPosition − x) / d          unit, from x TOWARD the light
///     attenuation = 1 / (kc + kl·d + kq·d²)
///     delivered   = I · attenuation                  f, what arrives at x
///
/// Return all four in a PointLightIncident. attenuation.constant/linear/quadratic are kc, kl, kq
/// (none negative, not all zero); [1, 0, 0] means no falloff.
///
/// Edge case: a light exactly at x (d = 0) has no direction: return distance 0 and delivered black
/// (l and attenuation are then not checked). Never return NaN.
PointLightIncident pointLightIncident(Vec3 lightPosition, Color I, Attenuation attenuation, Vec3 x) {
    PointLightIncident in;
    const Vec3 toLight = lightPosition - x;
    in.distance = glm::length(toLight);
    if (in.distance == 0.0f) return in;  // the light sits on x: no direction, nothing delivered
    in.l = toLight / in.distance;
    const float d = in.distance;
    in.attenuation = 1.0f / (attenuation.quadratic * d * d);
    in.delivered = I * in.attenuation;
    return in;
}

}  // namespace lightlab::exercise
