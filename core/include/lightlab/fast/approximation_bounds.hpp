#pragma once
/// \file approximation_bounds.hpp
/// What each approximation of the fast path may cost in accuracy, stated so that tests can check it
/// (tests/fast/test_approximations.cpp) and documentation can quote it (docs/performance.md).
#include <cmath>

namespace lightlab::fast {

/// Approximations::polynomialPow: for x in (0, 1] and p > 0 the relative error of x^p is at most
/// this (log2 by a degree-5 polynomial, abs. error 1.3e-5, times ln 2 · p; exp2 by a degree-4
/// polynomial, rel. error 2.9e-6; plus float rounding).
inline double polynomialPowRelativeError(double p) { return 1.0e-5 * p + 5.0e-6; }

/// Approximations::rsqrtNewton: 1/√x and 1/x from the hardware estimate and Newton steps are within
/// this relative error of the exact float result (x86: 12- or 14-bit estimates and one step; ARM:
/// 8-bit estimates and two steps). The image stays within 1 level, like the exact variant.
inline constexpr double kRsqrtNewtonRelativeError = 1.0e-6;

/// Approximations::schlickSpecular replaces x^n by x / (n − n x + x) (Schlick 1994): a different
/// lobe, not a converging approximation. Its largest difference from x^n over x in [0, 1], which
/// bounds the change of each light's specular factor, found by sampling (tests recompute it):
inline double schlickMaxDeviation(double n) {
    if (!(n > 0)) return 0;
    double worst = 0;
    for (int k = 0; k <= 20000; ++k) {
        const double x = k / 20000.0;
        worst = std::fmax(worst, std::fabs(std::pow(x, n) - x / (n - n * x + x)));
    }
    return worst;
}

}  // namespace lightlab::fast
