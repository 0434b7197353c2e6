#pragma once
/// \file lighting_terms.hpp
/// The lecture's formulas, one function per term, each citing its equation (docs/equations.md).
/// The explained path renders with exactly these functions, and the lab, student mode, the graders'
/// reference and the unit tests call the same ones. Vectors are unit and point away from the surface
/// (conventions.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "lightlab/color.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

/// The convention for negative dot products, a · b := max(0, a · b) (E2).
template <class Real> Real clampedDot(const Vec3T<Real>& a, const Vec3T<Real>& b) {
    return std::max(Real(0), glm::dot(a, b));
}

/// A cosine of two unit vectors, clamped to [0, 1] (E2): max(0, ·) is the convention, and the
/// upper clamp undoes rounding (1 + 6e-8 in float), which an exponent of 1e9 would turn into
/// e^60 -- a "cosine" power of 1e26 (docs/numerics.md, "Exponents").
template <class Real> Real clampedCosine(Real c) { return std::clamp(c, Real(0), Real(1)); }

/// cos^p θ for the angle θ between the unit vectors a and b, with max(0, cos θ) and 0^0 = 1 (E17):
/// exponent 0 means "no falloff", and an exponent that is not positive (negative or NaN: scene files
/// reject both, code could still pass them) counts as 0, so that 0^−1 = ∞ never happens.
/// Why not pow(a·b, p): near θ = 0 the dot product is 1 − θ²/2 rounded to ±ε (6e-8 in float), and
/// the exponent multiplies that error by p -- 6% at p = 1e6. For unit vectors
/// 1 − cos θ = |a − b|²/2 exactly, and the chord keeps its relative accuracy at small θ, so
/// cos^p θ = exp(p · log1p(−|a − b|²/2)) is accurate for any p (docs/numerics.md, "Exponents").
template <class Real> Real cosinePower(const Vec3T<Real>& a, const Vec3T<Real>& b, Real p) {
    if (!(p > Real(0))) return Real(1);
    const Real c = glm::dot(a, b);
    if (!(c > Real(0))) return Real(0);
    const Vec3T<Real> chord = a - b;
    const Real oneMinusCos = glm::dot(chord, chord) / Real(2);
    // Beyond 60° the dot product itself is accurate (relative error ≤ 2ε) and the chord is not needed.
    if (!(oneMinusCos < Real(0.5))) return std::pow(clampedCosine(c), p);
    return std::exp(p * std::log1p(-oneMinusCos));
}

/// Reflection of l about n, the ideal mirror direction: r = 2 (n·l) n − l (E12).
/// Uses the raw n·l, so r is defined for every l; the model only uses it when n·l > 0.
template <class Real> Vec3T<Real> reflectAboutNormal(const Vec3T<Real>& n, const Vec3T<Real>& l) {
    return Real(2) * glm::dot(n, l) * n - l;
}

/// Half vector h = (l + e) / |l + e| (E14).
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

/// Lambert's cosine law (E11): the diffuse factor max(0, n·l), and at most 1:
/// n·l of two unit vectors can round to 1 + ε, and diffuse must never exceed I0 · r_d (found by
/// fuzz_shading; docs/numerics.md, "Exponents").
template <class Real> Real lambertFactor(Real nDotL) { return clampedCosine(nDotL); }

/// Phong's specular factor [n·l > 0] · max(0, r·e)^p (E13): zero for a light behind the surface.
/// From the vectors r and e (unit), not from r·e: accurate for large p (cosinePower, E17).
template <class Real> Real phongSpecularFactor(Real nDotL, const Vec3T<Real>& r, const Vec3T<Real>& e, Real p) {
    if (!(nDotL > Real(0))) return Real(0);
    return cosinePower(r, e, p);
}

/// Blinn-Phong's specular factor [n·l > 0] · max(0, n·h)^q (E15): zero for a light behind the surface.
/// From the vectors n and h (unit), not from n·h: accurate for large q (cosinePower, E17).
template <class Real> Real blinnPhongSpecularFactor(Real nDotL, const Vec3T<Real>& n, const Vec3T<Real>& h, Real q) {
    if (!(nDotL > Real(0))) return Real(0);
    return cosinePower(n, h, q);
}

/// The cone test of the spot falloff (E7): whether a point lies inside a spot's cone, α ≤ Θ, with α the angle between the unit axis and the
/// direction from the light to the point, w = −l (l unit, toward the light).
/// Compared as chords, not as cosines: for a 0.01° cone cos Θ = 1 − 1.5e-8 rounds to 1 in float and
/// the cone would vanish. |axis − w|² = 4 sin²(α/2) keeps small angles, |axis + w|² = 4 cos²(α/2)
/// keeps angles near 180° (docs/numerics.md, "Spot cone"). Θ is clamped to [0°, 180°]: 0° lights
/// only the axis itself, 180° every direction.
template <class Real> bool insideSpotCone(const Vec3T<Real>& axis, const Vec3T<Real>& l, double cutoffDeg) {
    if (cutoffDeg >= 180) return true;
    const double halfCutoff = std::max(0.0, cutoffDeg) * std::numbers::pi / 360.0;  // Θ/2 in radians
    if (cutoffDeg <= 90) {
        const Vec3T<Real> towardAxis = axis + l;  // axis − w
        const double s = 2 * std::sin(halfCutoff);
        return double(glm::dot(towardAxis, towardAxis)) <= s * s;
    }
    const Vec3T<Real> awayFromAxis = axis - l;  // axis + w
    const double c = 2 * std::cos(halfCutoff);
    return double(glm::dot(awayFromAxis, awayFromAxis)) >= c * c;
}

/// The spot falloff (E7): 0 outside the cone, else max(0, cos α)^n with 0^0 = 1 (E17), α between the
/// axis and −l. From the vectors, so that small cones and large n stay accurate (insideSpotCone,
/// cosinePower). SpotLight's incidence (lights/spot_light.cpp) computes its emission with it.
template <class Real> Real spotFactor(const Vec3T<Real>& axis, const Vec3T<Real>& l, double cutoffDeg, Real exponent) {
    if (!insideSpotCone(axis, l, cutoffDeg)) return Real(0);
    return cosinePower(axis, Vec3T<Real>(-l), exponent);
}

/// Distance attenuation [kc, kl, kq]: 1 / (kc + kl d + kq d²) (E6). Scene validation guarantees that
/// the denominator is positive for every d > 0 (not all of kc, kl, kq are zero, none negative).
inline constexpr double kMinAttenuationDenominator = 1e-30;
struct Attenuation {
    double constant = 1, linear = 0, quadratic = 0;
    bool isNone() const { return constant == 1 && linear == 0 && quadratic == 0; }
};
/// The attenuation factor 1 / (kc + kl d + kq d²) at distance d (E6).
template <class Real> Real attenuationFactor(const Attenuation& a, Real d) {
    // A term with a zero coefficient is left out, not multiplied: when d overflows (a light 1e20
    // away in float) 0 · ∞ would make the whole factor NaN (docs/numerics.md, "Attenuation").
    Real denominator = Real(a.constant);
    if (a.linear != 0) denominator += Real(a.linear) * d;
    if (a.quadratic != 0) denominator += Real(a.quadratic) * d * d;
    // With kc = 0 a light very close to the surface divides by (almost) zero; the limit is +∞.
    // We cap the factor at 1e30 so that no Inf or NaN reaches an image (docs/numerics.md). The same
    // cap holds for what only code can construct: kc = kl = kq = 0, or negative coefficients.
    if (!(denominator > Real(kMinAttenuationDenominator))) return Real(1 / kMinAttenuationDenominator);
    return Real(1) / denominator;
}

}  // namespace lightlab
