// wrong/ex09_last_entry_outside: θ = θ_last taken as outside the table (>= instead of >)
// (derived from solutions/ex09_goniometric_table.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 09: Goniometric table lookup (docs/equations.md#e8).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {

/// The interval [axis[i], axis[i+1]] holding v (the last one for v = axis.back()), and v's fraction in it.
float locate(const std::vector<float>& axis, float v, std::size_t& i) {
    i = 0;
    while (i + 2 < axis.size() && v >= axis[i + 1]) ++i;
    const float fraction = (v - axis[i]) / (axis[i + 1] - axis[i]);
    return std::clamp(fraction, 0.0f, 1.0f);
}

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
    const std::vector<float>& thetas = table.thetaDeg;
    if (thetaDeg < thetas.front() || thetaDeg >= thetas.back()) return 0.0f;  // no light outside the table
    std::size_t i = 0, j = 0;
    const float s = locate(thetas, thetaDeg, i);
    float t = 0.0f;
    std::size_t jNext = 0;
    if (table.phiDeg.size() > 1) {
        t = locate(table.phiDeg, phiDeg, j);
        jNext = j + 1;
    }
    const float lowPhi = (1 - s) * table.at(j, i) + s * table.at(j, i + 1);
    const float highPhi = (1 - s) * table.at(jNext, i) + s * table.at(jNext, i + 1);
    return (1 - t) * lowPhi + t * highPhi;
}

}  // namespace lightlab::exercise
