// Exercise 06: Blinn-Phong specular (docs/equations.md#e15).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Blinn-Phong's specular term (E15), with the
/// model's conventions: max(0, ·) on the dot product, no specular from a light behind the surface:
///
///     specular = r_s ∘ I · max(0, n·h)^q     if n·l > 0
///              = 0                           if n·l ≤ 0
///     h = (l + e) / |l + e|                  (ex05)
///
/// n, l, e, rs, I as in ex04; q ≥ 0 the Blinn-Phong shininess.
///
/// Edge cases: a light behind the surface gives black; q = 0 gives r_s ∘ I for every light in front
/// (pow(0, 0) = 1); l = −e takes h from ex05's limit (the grader tests it here too).
/// You need h from ex05: copy your function into the unnamed namespace below.
Color blinnPhongSpecular(Vec3 n, Vec3 l, Vec3 e, Color rs, Color I, float q) {
    throw NotImplemented("ex06",
                         "compute h = normalize(l + e), then raise max(0, n·h) to the power q; black when n·l <= 0");
}

}  // namespace lightlab::exercise
