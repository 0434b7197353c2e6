// wrong/ex04_reflect_plus_l: r = 2 (n·l) n + l (the sign of l)
// (derived from solutions/ex04_phong_specular.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 04: Phong specular (docs/equations.md#e13).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {

/// r = 2 (n·l) n − l (ex03).
Vec3 reflect(Vec3 n, Vec3 l) { return 2.0f * glm::dot(n, l) * n + l; }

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
    if (glm::dot(n, l) <= 0.0f) return Color(0.0f);  // the light is behind the surface
    const Vec3 r = reflect(n, l);
    return rs * I * std::pow(std::max(0.0f, glm::dot(r, e)), p);
}

}  // namespace lightlab::exercise
