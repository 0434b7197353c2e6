// Exercise 07: Point light: l and attenuation (docs/equations.md#e3).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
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
    throw NotImplemented("ex07", "l = normalize(lightPosition - x), attenuation = 1 / (kc + kl d + kq d^2)");
}

}  // namespace lightlab::exercise
