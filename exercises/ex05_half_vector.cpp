// Exercise 05: Half vector h (docs/equations.md#e14).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// The half vector (E14):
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
    throw NotImplemented("ex05", "normalize l + e; when |l + e| is (almost) 0 return the limit described above");
}

}  // namespace lightlab::exercise
