#pragma once
// The polynomials of Approximations::polynomialPow: x^p = exp2(p · log2 x).
// Fitted near-minimax (iteratively reweighted least squares on Chebyshev nodes, in double):
//   log2(1 + u) ≈ u (c1 + u (c2 + u (c3 + u (c4 + u c5)))),  u = m − 1, m in [0.75, 1.5):
//       absolute error ≤ 1.3e-5
//   2^f ≈ 1 + f (c1 + f (c2 + f (c3 + f c4))),  f in [−0.5, 0.5]:  relative error ≤ 2.9e-6
// Hence, with float rounding, for x in (0, 1]: |approx(x^p) / x^p − 1| ≤ 1e-5 p + 5e-6
// (ln 2 · 1.3e-5 = 9.1e-6 per unit of p): polynomialPowRelativeError in
// lightlab/fast/approximation_bounds.hpp; tests/fast checks it on a sweep of x and p.
namespace lightlab::fast::polynomials {

inline constexpr float kLog2C1 = 1.4424947699301411f;
inline constexpr float kLog2C2 = -0.721482792242898f;
inline constexpr float kLog2C3 = 0.4909742977003144f;
inline constexpr float kLog2C4 = -0.3714211656736311f;
inline constexpr float kLog2C5 = 0.1901114685812115f;

inline constexpr float kExp2C1 = 0.6931241895204452f;
inline constexpr float kExp2C2 = 0.24024096914955828f;
inline constexpr float kExp2C3 = 0.05590645348137401f;
inline constexpr float kExp2C4 = 0.0095829553674411f;

}  // namespace lightlab::fast::polynomials
