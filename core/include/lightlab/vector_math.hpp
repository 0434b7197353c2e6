#pragma once
/// \file vector_math.hpp
/// Vectors (GLM) and the few guarded operations the model needs. Functions are named (dot, cross,
/// normalizeOr); no operator tricks.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "lightlab/conventions.hpp"

namespace lightlab {

template <class Real> using Vec3T = glm::vec<3, Real, glm::defaultp>;
using Vec3 = glm::dvec3;    ///< a direction (scene data is stored in double)
using Point3 = glm::dvec3;  ///< a position
using Vec3F = glm::vec3;

using glm::cross;
using glm::dot;
using glm::length;

template <class Real> bool isFinite(const Vec3T<Real>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Unit vector along v, or nothing when v is too short (or not finite) to have a direction.
/// Why not glm::normalize: it divides by zero and returns NaN silently.
/// The length is computed with a scale first, so 1e-200 and 1e200 components still normalise.
template <class Real> std::optional<Vec3T<Real>> tryNormalize(const Vec3T<Real>& v) {
    // Every component is checked: std::max skips a NaN that is not the first argument.
    if (!isFinite(v)) return std::nullopt;
    const Real scale = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(scale > Real(0))) return std::nullopt;
    const Vec3T<Real> w = v / scale;
    const Real len = std::sqrt(glm::dot(w, w));
    return w / len;
}

/// Unit vector along v, or `fallback` when v has no direction.
template <class Real> Vec3T<Real> normalizeOr(const Vec3T<Real>& v, const Vec3T<Real>& fallback) {
    auto u = tryNormalize(v);
    return u ? *u : fallback;
}

/// |v| without overflow or underflow on the way: glm::length squares the components, so in float a
/// vector of length 2e19 has length ∞ and one of length 1e-23 has length 0 (docs/numerics.md,
/// "Lengths and directions"). Scaling by the largest component first keeps every finite length.
template <class Real> Real scaledLength(const Vec3T<Real>& v) {
    if (!isFinite(v)) return std::numeric_limits<Real>::infinity();  // not a finite vector
    const Real scale = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(scale > Real(0))) return Real(0);
    const Vec3T<Real> w = v / scale;
    return scale * std::sqrt(glm::dot(w, w));
}

/// The angle between a and b in radians (need not be unit). atan2(|a × b|, a · b) is accurate at
/// every angle; acos(a · b) is not: near 0° and 180° a cosine off by one rounding step moves the
/// angle by sqrt(2 ε), i.e. 3e-4 rad in float, 1.5e-8 rad in double (docs/numerics.md, "Angles").
template <class Real> Real angleBetween(const Vec3T<Real>& a, const Vec3T<Real>& b) {
    const auto ua = tryNormalize(a), ub = tryNormalize(b);
    if (!ua || !ub) return Real(0);
    return std::atan2(scaledLength(glm::cross(*ua, *ub)), glm::dot(*ua, *ub));
}

/// Any unit vector perpendicular to the unit vector a (used to build frames).
/// For a unit a the cross product has length ≥ 0.43; a zero or non-finite a (not a direction) gets
/// the z axis instead of glm::normalize's NaN (docs/numerics.md, "Lengths and directions").
template <class Real> Vec3T<Real> anyPerpendicular(const Vec3T<Real>& a) {
    const Vec3T<Real> helper = std::abs(a.x) < Real(0.9) ? Vec3T<Real>(1, 0, 0) : Vec3T<Real>(0, 1, 0);
    return normalizeOr(glm::cross(a, helper), Vec3T<Real>(0, 0, 1));
}

}  // namespace lightlab
