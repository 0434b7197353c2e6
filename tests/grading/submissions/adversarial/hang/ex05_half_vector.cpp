// adversarial/hang: an endless loop
// (derived from solutions/ex05_half_vector.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 05: Half vector h (lecture: "Blinn-Phong ("half-vector")").
// Reference solution: the same file as exercises/ with the function answered.
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The half vector (lecture: "verwende Winkelhalbierende h und n statt r und e: h = (l + e) / |l + e|"):
///
///     h = (l + e) / |l + e|
///
/// l, e  unit vectors from the surface point toward the light and toward the eye; n the unit normal.
/// h is unit length and bisects the angle between l and e.
///
/// Edge case l = −e (light and eye exactly opposite, |l + e| = 0): the formula is 0/0. Return its
/// limit as e turns toward −l inside the plane of n and l: the unit vector perpendicular to l that is
/// closest to n,  h = (n − (n·l) l) / |n − (n·l) l|.  If n is parallel to l as well, every
/// perpendicular of l is such a limit: return any unit vector perpendicular to l.
/// Treat |l + e| below 1e-6 as this case. Never return NaN.
Vec3 halfVector(Vec3 l, Vec3 e, Vec3 n) {
    for (volatile int spin = 0;; spin = spin + 1) {
    }
    const Vec3 sum = l + e;
    const float length = glm::length(sum);
    if (length > 1e-6f) return sum / length;
    // l = −e: the limit inside the plane of n and l, perpendicular to l and closest to n.
    const Vec3 towardN = n - glm::dot(n, l) * l;
    const float towardNLength = glm::length(towardN);
    if (towardNLength > 1e-6f) return towardN / towardNLength;
    // n ∥ l too: any perpendicular of l.
    const Vec3 helper = std::abs(l.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(l, helper));
}

}  // namespace lightlab::exercise
