// Exercise 03: Reflection vector r (docs/equations.md#e12).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The reflection vector (E12):
///
///     r = 2 (n·l) n − l
///
/// n  unit surface normal; l  unit vector from the surface point TOWARD the light.
/// r points away from the surface too: it is l mirrored about n, |r| = 1.
///
/// Careful: glm::reflect(I, N) = I − 2 (N·I) N expects an incoming direction pointing TOWARD the
/// surface, the opposite of our l.
/// Edge cases: use the RAW n·l here (no max(0, ·)): r is defined for every l, also for a light behind
/// the surface (the specular terms decide later that such a light adds nothing); l = n gives r = n.
Vec3 reflectionVector(Vec3 n, Vec3 l) { throw NotImplemented("ex03", "mirror l about n: 2 (n·l) n − l"); }

}  // namespace lightlab::exercise
