// wrong/ex06_integer_exponent: the exponent cut to an integer (int(q))
// (derived from solutions/ex06_blinn_phong.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 06: Blinn-Phong specular (docs/equations.md#e15).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {

/// h = (l + e) / |l + e| with its limit for l = −e (ex05).
Vec3 halfVector(Vec3 l, Vec3 e, Vec3 n) {
    const Vec3 sum = l + e;
    const float length = glm::length(sum);
    if (length > 1e-6f) return sum / length;
    const Vec3 towardN = n - glm::dot(n, l) * l;
    const float towardNLength = glm::length(towardN);
    if (towardNLength > 1e-6f) return towardN / towardNLength;
    const Vec3 helper = std::abs(l.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(l, helper));
}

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
    if (glm::dot(n, l) <= 0.0f) return Color(0.0f);  // the light is behind the surface
    const Vec3 h = halfVector(l, e, n);
    const int whole = int(q);  // the exponent cut to an integer
    return rs * I * std::pow(std::max(0.0f, glm::dot(n, h)), float(whole));
}

}  // namespace lightlab::exercise
