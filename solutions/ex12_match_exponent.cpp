// Exercise 12: Match Blinn-Phong q to Phong p (docs/equations.md#e24).
// Reference solution: the same file as exercises/ with the function answered.
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// Which Blinn-Phong exponent q gives "the same" highlight as Phong with exponent p? (E24).
/// Put l, n and e in one plane and turn e away from the mirror direction r by an angle δ. Then the
/// angle between n and h is δ/2 (h bisects l and e), so
///
///     Phong:        (r·e)^p = cos^p δ
///     Blinn-Phong:  (n·h)^q = cos^q (δ/2)
///
/// The two curves cannot agree at every δ. Match them where the highlight has fallen to half its
/// peak: find δ½ with cos^p δ½ = 1/2, then choose q with cos^q (δ½ / 2) = 1/2:
///
///     δ½ = acos(2^(−1/p)),     q = ln(1/2) / ln(cos(δ½ / 2))
///
/// p > 0 (the grader uses p from 0.5 to 300); p = 0 means no highlight at all: return q = 0.
/// Edge cases: for a narrow highlight (large p) q approaches 4p, but 4p is only that limit: for
/// p = 1 the match is q ≈ 4.82. Float precision matters for large p: use double inside if needed.
float blinnPhongExponentMatchingPhong(float p) {
    if (p == 0.0f) return 0.0f;                                          // no highlight: both factors are 1 everywhere
    const double halfWidth = std::acos(std::pow(0.5, 1.0 / double(p)));  // δ½, where cos^p δ = 1/2
    return float(std::log(0.5) / std::log(std::cos(halfWidth / 2.0)));
}

}  // namespace lightlab::exercise
