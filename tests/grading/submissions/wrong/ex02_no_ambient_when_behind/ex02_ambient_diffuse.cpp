// wrong/ex02_no_ambient_when_behind: returns black (no ambient) for a light behind the surface
// (derived from solutions/ex02_ambient_diffuse.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 02: Ambient + diffuse (lecture: "Diffuse Reflexion (ambienter Term)").
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Ambient plus diffuse (lecture: "Füge für alle Objekte einen ambienten Beleuchtungsterm ein:
/// I = I_a + I0 · n·l"; with the material colour of the full model, I = r_d I_a + r_d cos φ I_j):
///
///     result = r_d ∘ I_a + r_d ∘ I · max(0, n·l)
///
/// n, l, rd, I as in ex01; Ia is the ambient light I_a. The surface reflects the ambient light with
/// its diffuse colour r_d too.
///
/// Edge cases: the ambient term does not depend on the light: a light behind the surface still leaves
/// r_d ∘ I_a; I = 0 gives exactly the ambient term.
Color ambientPlusDiffuse(Vec3 n, Vec3 l, Color rd, Color Ia, Color I) {
    if (glm::dot(n, l) <= 0.0f) return Color(0.0f);
    return rd * Ia + rd * I * glm::dot(n, l);
}

}  // namespace lightlab::exercise
