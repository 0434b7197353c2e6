#pragma once
/// \file lighting_terms.hpp
/// The lecture's formulas, one small function each (seed: "Diffuse Reflexion", "Spiegelnde
/// Reflexion", "Blinn-Phong"). Every path of LightLab -- explained, fast, the graders' reference --
/// rests on these definitions. Vectors are unit and point away from the surface (conventions.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "lightlab/color.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

/// The seed's convention for negative dot products: a · b := max(0, a · b).
template <class Real> Real clampedDot(const Vec3T<Real>& a, const Vec3T<Real>& b) {
    return std::max(Real(0), glm::dot(a, b));
}

/// x^p for x ≥ 0 with the limit a student expects: 0^0 = 1 (exponent 0 means "no falloff"),
/// and 0^p = 0 for p > 0. std::pow already does this; the name states that it is intended.
template <class Real> Real powerWithZeroToZeroIsOne(Real x, Real p) {
    if (p == Real(0)) return Real(1);
    if (x <= Real(0)) return Real(0);
    return std::pow(x, p);
}

/// Reflection of l about n (seed: r is the ideal mirror direction): r = 2 (n·l) n − l.
/// Uses the raw n·l, so r is defined for every l; the model only uses it when n·l > 0.
template <class Real> Vec3T<Real> reflectAboutNormal(const Vec3T<Real>& n, const Vec3T<Real>& l) {
    return Real(2) * glm::dot(n, l) * n - l;
}

/// Half vector h = (l + e) / |l + e| (seed: "Winkelhalbierende").
/// When l ≈ −e the sum has no direction (0/0). We take the limit inside the plane of n and l:
/// the unit vector perpendicular to l that is closest to n (and, if n ∥ l too, any perpendicular).
/// Documented in docs/numerics.md; it only matters for a viewer behind the surface.
template <class Real> Vec3T<Real> halfVector(const Vec3T<Real>& l, const Vec3T<Real>& e, const Vec3T<Real>& n) {
    const Vec3T<Real> sum = l + e;
    // |l + e|² = 2 + 2 l·e for unit vectors; below 1e-12 relative the direction is noise.
    if (glm::dot(sum, sum) > Real(1e-12)) {
        if (auto h = tryNormalize(sum)) return *h;
    }
    const Vec3T<Real> towardN = n - glm::dot(n, l) * l;
    if (auto h = tryNormalize(towardN)) return *h;
    return anyPerpendicular(l);
}

/// Lambert's cosine law (seed: I = I0 cos θ = I0 · n·l): the diffuse factor max(0, n·l).
template <class Real> Real lambertFactor(Real nDotL) { return std::max(Real(0), nDotL); }

/// Phong's specular factor (seed: I_spec = r_s I0 (r·e)^p), zero for a light behind the surface.
template <class Real> Real phongSpecularFactor(Real nDotL, Real rDotE, Real p) {
    if (!(nDotL > Real(0))) return Real(0);
    return powerWithZeroToZeroIsOne(std::max(Real(0), rDotE), p);
}

/// Blinn-Phong's specular factor (seed: I'_spec = r_s I0 (h·n)^q), zero for a light behind the surface.
template <class Real> Real blinnPhongSpecularFactor(Real nDotL, Real nDotH, Real q) {
    if (!(nDotL > Real(0))) return Real(0);
    return powerWithZeroToZeroIsOne(std::max(Real(0), nDotH), q);
}

/// Spot falloff (seed: "Strahler"): 0 if cos α < cos Θ, else cos^n α (with 0^0 = 1).
/// cosAlpha is the cosine between the spot axis and the direction from the light to the point (−l).
template <class Real> Real spotFactor(Real cosAlpha, Real cosCutoff, Real exponent) {
    if (cosAlpha < cosCutoff) return Real(0);
    return powerWithZeroToZeroIsOne(std::max(Real(0), cosAlpha), exponent);
}

/// Distance attenuation [kc, kl, kq]: 1 / (kc + kl d + kq d²). Scene validation guarantees that
/// the denominator is positive for every d > 0 (not all of kc, kl, kq are zero, none negative).
inline constexpr double kMinAttenuationDenominator = 1e-30;
struct Attenuation {
    double constant = 1, linear = 0, quadratic = 0;
    bool isNone() const { return constant == 1 && linear == 0 && quadratic == 0; }
};
template <class Real> Real attenuationFactor(const Attenuation& a, Real d) {
    const Real denominator = Real(a.constant) + Real(a.linear) * d + Real(a.quadratic) * d * d;
    // With kc = 0 a light very close to the surface divides by (almost) zero; the limit is +∞.
    // We cap the factor at 1e30 so that no Inf or NaN reaches an image (docs/numerics.md).
    return Real(1) / std::max(denominator, Real(kMinAttenuationDenominator));
}

}  // namespace lightlab
