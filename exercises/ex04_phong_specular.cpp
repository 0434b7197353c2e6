// Exercise 04: Phong specular (docs/equations.md#e13).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Phong's specular term (E13), with the model's
/// conventions: max(0, ·) on the dot product and no specular from a light behind the surface:
///
///     specular = r_s ∘ I · max(0, r·e)^p     if n·l > 0
///              = 0                           if n·l ≤ 0
///     r = 2 (n·l) n − l                      (ex03)
///
/// n, l  as before; e  unit vector from the surface point TOWARD the eye;
/// rs    the specular colour r_s; I  what the light delivers; p ≥ 0 the shininess ("Glanzzahl").
///
/// Edge cases: a light behind the surface (n·l ≤ 0) gives black even when r·e > 0; r·e < 0 gives 0
/// (for p > 0); p = 0 gives r_s ∘ I for every light in front (pow(0, 0) = 1); large p (hundreds)
/// must not turn into NaN or Inf.
/// You need r from ex03: copy your function into the unnamed namespace below (each exercise is
/// graded on its own, so it cannot call another file's function).
Color phongSpecular(Vec3 n, Vec3 l, Vec3 e, Color rs, Color I, float p) {
    throw NotImplemented("ex04", "reflect l about n, then raise max(0, r·e) to the power p; black when n·l <= 0");
}

}  // namespace lightlab::exercise
