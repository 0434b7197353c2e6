// Exercise 09: Goniometric table lookup (docs/equations.md#e8).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Bilinear lookup in a goniometric table (E8):
///
///     find i with θ_i ≤ θ ≤ θ_{i+1} and j with φ_j ≤ φ ≤ φ_{j+1}
///     s = (θ − θ_i) / (θ_{i+1} − θ_i),   t = (φ − φ_j) / (φ_{j+1} − φ_j)
///     I = (1−t) [(1−s) T(j, i) + s T(j, i+1)]  +  t [(1−s) T(j+1, i) + s T(j+1, i+1)]
///
/// T(j, i) = table.at(j, i) = table.values[j * thetaDeg.size() + i] (φ index first).
/// thetaDeg is strictly ascending with at least two entries. phiDeg has ONE entry (rotational
/// symmetry: interpolate in θ only) or runs from 0 to 360 inclusive (the column at 360 repeats 0).
/// thetaDeg in degrees from the lamp's axis; phiDeg in [0, 360].
///
/// Edge cases: θ outside [θ_first, θ_last] gives 0 (the table says nothing there: no light);
/// θ exactly on an entry returns that entry (also θ_last); φ = 360 gives the same as φ = 0.
float tableLookup(const IntensityTable& table, float thetaDeg, float phiDeg) {
    throw NotImplemented("ex09", "locate the θ and φ intervals, then interpolate linearly in θ and in φ");
}

}  // namespace lightlab::exercise
