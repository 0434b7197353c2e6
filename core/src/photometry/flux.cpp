// Luminous flux Φ = ∫ I dω (LM-63 tables: candela in, lumen out). The solid-angle element is
// dω = sin θ dθ dφ in type C coordinates and dω = cos V dV dH in types A and B (V is a latitude).
#include "lightlab/photometry/flux.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace lightlab {

namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

/// ∫ over [a, b] of the two linear "hat" pieces (b − t)/h and (t − a)/h against the polar weight
/// (sin t for type C, cos t for types A/B), in closed form (integration by parts).
void hatWeights(double a, double b, bool typeC, double& left, double& right) {
    const double h = b - a;
    if (typeC) {  // ∫ (b − t) sin t dt = (b − a) cos a − (sin b − sin a);  ∫ (t − a) sin t dt = sin b − sin a − (b − a) cos b
        left = (h * std::cos(a) - (std::sin(b) - std::sin(a))) / h;
        right = (std::sin(b) - std::sin(a) - h * std::cos(b)) / h;
    } else {  // ∫ (b − t) cos t dt = cos a − cos b − (b − a) sin a;  ∫ (t − a) cos t dt = (b − a) sin b + cos b − cos a
        left = (std::cos(a) - std::cos(b) - h * std::sin(a)) / h;
        right = (h * std::sin(b) + std::cos(b) - std::cos(a)) / h;
    }
}

/// ∫ over [a, b] of the polar weight alone.
double weightIntegral(double a, double b, bool typeC) {
    return typeC ? std::cos(a) - std::cos(b) : std::sin(b) - std::sin(a);
}

/// Per-entry weights of the first (polar) axis, in radians.
std::vector<double> polarWeights(const std::vector<double>& deg, bool typeC, TableInterpolation interpolation) {
    std::vector<double> w(deg.size(), 0.0);
    if (deg.size() < 2) return w;  // a single θ: a set of measure zero
    for (std::size_t i = 0; i + 1 < deg.size(); ++i) {
        const double a = deg[i] * kRadians, b = deg[i + 1] * kRadians;
        if (interpolation == TableInterpolation::Nearest) {
            const double mid = 0.5 * (a + b);
            w[i] += weightIntegral(a, mid, typeC);
            w[i + 1] += weightIntegral(mid, b, typeC);
        } else {
            double left = 0, right = 0;
            hatWeights(a, b, typeC, left, right);
            w[i] += left;
            w[i + 1] += right;
        }
    }
    return w;
}

/// Per-entry weights of the second (azimuthal) axis: the trapezoid rule (exact for linear pieces),
/// or the cell lengths for nearest (the same numbers: half of each neighbouring interval).
std::vector<double> azimuthWeights(const std::vector<double>& deg) {
    if (deg.size() == 1) return {2 * std::numbers::pi};  // rotational symmetry
    std::vector<double> w(deg.size(), 0.0);
    for (std::size_t j = 0; j + 1 < deg.size(); ++j) {
        const double h = (deg[j + 1] - deg[j]) * kRadians;
        w[j] += 0.5 * h;
        w[j + 1] += 0.5 * h;
    }
    return w;
}

/// 8-point Gauss-Legendre nodes and weights on [−1, 1].
constexpr double kGaussNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                   0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGaussWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                     0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

double cubicFlux(const GoniometricTable& t) {
    const bool typeC = t.system == PhotometricSystem::TypeC;
    if (t.thetaDeg.size() < 2) return 0.0;
    std::vector<double> phiEdges = t.phiDeg;
    double phiFactor = 1.0;
    if (phiEdges.size() == 1) {  // rotational symmetry: integrate θ at that φ and multiply by 2π
        phiEdges = {t.phiDeg[0], t.phiDeg[0]};
        phiFactor = 2 * std::numbers::pi;
    }
    double sum = 0;
    for (std::size_t i = 0; i + 1 < t.thetaDeg.size(); ++i) {
        const double a = t.thetaDeg[i], b = t.thetaDeg[i + 1];
        for (std::size_t j = 0; j + 1 < phiEdges.size(); ++j) {
            const double c = phiEdges[j], d = phiEdges[j + 1];
            const bool flat = d == c;
            double cell = 0;
            for (int u = 0; u < 8; ++u) {
                const double th = 0.5 * (a + b) + 0.5 * (b - a) * kGaussNodes[u];
                const double polar = typeC ? std::sin(th * kRadians) : std::cos(th * kRadians);
                for (int v = 0; v < (flat ? 1 : 8); ++v) {
                    const double ph = flat ? c : 0.5 * (c + d) + 0.5 * (d - c) * kGaussNodes[v];
                    const double wv = flat ? 1.0 : kGaussWeights[v] * 0.5 * (d - c) * kRadians;
                    cell += kGaussWeights[u] * wv * polar * t.sampleTableCoordinates(th, ph);
                }
            }
            sum += cell * 0.5 * (b - a) * kRadians;
        }
    }
    return sum * phiFactor;
}

}  // namespace

double luminousFlux(const GoniometricTable& t) {
    if (t.thetaDeg.empty() || t.phiDeg.empty()) return 0.0;
    if (t.interpolation == TableInterpolation::CatmullRom) return cubicFlux(t);
    const bool typeC = t.system == PhotometricSystem::TypeC;
    const std::vector<double> wTheta = polarWeights(t.thetaDeg, typeC, t.interpolation);
    const std::vector<double> wPhi = azimuthWeights(t.phiDeg);
    double sum = 0;
    for (std::size_t j = 0; j < t.phiDeg.size(); ++j)
        for (std::size_t i = 0; i < t.thetaDeg.size(); ++i) sum += t.at(j, i) * wTheta[i] * wPhi[j];
    return sum;
}

double luminousFluxByQuadrature(const GoniometricTable& t, int nTheta, int nPhi) {
    const double dTheta = 180.0 / nTheta, dPhi = 360.0 / nPhi;
    double sum = 0;
    for (int i = 0; i < nTheta; ++i) {
        const double theta = (i + 0.5) * dTheta;
        double ring = 0;
        for (int j = 0; j < nPhi; ++j) ring += t.sample(theta, (j + 0.5) * dPhi);
        sum += ring * std::sin(theta * kRadians);
    }
    return sum * dTheta * kRadians * dPhi * kRadians;
}

}  // namespace lightlab
