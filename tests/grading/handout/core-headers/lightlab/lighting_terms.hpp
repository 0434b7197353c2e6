#pragma once
/// \file lighting_terms.hpp
/// The handout's form of core's lighting terms: declarations only. The formulas are what the
/// exercises ask for, so their code is in the prebuilt library (liblightlab_core.a, for
/// double and float), not here (docs/grading.md#the-handout-without-core-source). Vectors are unit and
/// point away from the surface (conventions.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "lightlab/color.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

/// max(0, a · b) (E2).
template <class Real> Real clampedDot(const Vec3T<Real>& a, const Vec3T<Real>& b);
/// A cosine clamped to [0, 1] (E2).
template <class Real> Real clampedCosine(Real c);
/// cos^p θ for the angle θ between the unit vectors a and b, with 0^0 = 1 (E17).
template <class Real> Real cosinePower(const Vec3T<Real>& a, const Vec3T<Real>& b, Real p);
/// The reflection r of l about n (E12).
template <class Real> Vec3T<Real> reflectAboutNormal(const Vec3T<Real>& n, const Vec3T<Real>& l);
/// The half vector h of l and e, with its limit for l = −e (E14).
template <class Real> Vec3T<Real> halfVector(const Vec3T<Real>& l, const Vec3T<Real>& e, const Vec3T<Real>& n);
/// Lambert's diffuse factor (E11).
template <class Real> Real lambertFactor(Real nDotL);
/// Phong's specular factor (E13).
template <class Real> Real phongSpecularFactor(Real nDotL, const Vec3T<Real>& r, const Vec3T<Real>& e, Real p);
/// Blinn-Phong's specular factor (E15).
template <class Real> Real blinnPhongSpecularFactor(Real nDotL, const Vec3T<Real>& n, const Vec3T<Real>& h, Real q);
/// Whether a point lies inside a spot's cone of half-angle cutoffDeg (E7).
template <class Real> bool insideSpotCone(const Vec3T<Real>& axis, const Vec3T<Real>& l, double cutoffDeg);
/// The spot falloff (E7).
template <class Real> Real spotFactor(const Vec3T<Real>& axis, const Vec3T<Real>& l, double cutoffDeg, Real exponent);

/// Distance attenuation [kc, kl, kq] (E6).
inline constexpr double kMinAttenuationDenominator = 1e-30;
struct Attenuation {
    double constant = 1, linear = 0, quadratic = 0;
    bool isNone() const { return constant == 1 && linear == 0 && quadratic == 0; }
};
/// The attenuation factor at distance d (E6).
template <class Real> Real attenuationFactor(const Attenuation& a, Real d);

}  // namespace lightlab
