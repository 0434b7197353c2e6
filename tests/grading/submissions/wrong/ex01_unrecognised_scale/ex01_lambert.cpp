// wrong/ex01_unrecognised_scale: a stray factor 0.9 that no recogniser knows (the hints must say they are fallbacks)
// (derived from solutions/ex01_lambert.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 01: Lambert diffuse (docs/equations.md#e11).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Lambert's cosine law (E11, with the max(0, ·) of E2):
///
///     diffuse = r_d ∘ I · max(0, n·l)
///
/// n   unit surface normal
/// l   unit vector from the surface point TOWARD the light
/// rd  the diffuse colour r_d
/// I   what the light delivers at the point (linear RGB)
/// ∘ is the per-channel product: in GLM simply rd * I.
///
/// Edge cases: a light behind the surface (n·l < 0) gives black, never a negative colour; a grazing
/// light (n·l = 0) gives black; n·l = 1 gives r_d ∘ I.
Color lambertDiffuse(Vec3 n, Vec3 l, Color rd, Color I) {
    const float nDotL = glm::dot(n, l);
    return 0.9f * rd * I * std::max(0.0f, nDotL);
}

}  // namespace lightlab::exercise
