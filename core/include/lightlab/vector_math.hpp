#pragma once
/// \file vector_math.hpp
/// Vectors (GLM) and the few guarded operations the model needs. Functions are named (dot, cross,
/// normalizeOr); no operator tricks.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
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

/// Unit vector along v, or nothing when v is too short (or not finite) to have a direction.
/// Why not glm::normalize: it divides by zero and returns NaN silently.
/// The length is computed with a scale first, so 1e-200 and 1e200 components still normalise.
template <class Real>
std::optional<Vec3T<Real>> tryNormalize(const Vec3T<Real>& v) {
    const Real scale = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(scale > Real(0)) || !std::isfinite(scale)) return std::nullopt;
    const Vec3T<Real> w = v / scale;
    const Real len = std::sqrt(glm::dot(w, w));
    return w / len;
}

/// Unit vector along v, or `fallback` when v has no direction.
template <class Real>
Vec3T<Real> normalizeOr(const Vec3T<Real>& v, const Vec3T<Real>& fallback) {
    auto u = tryNormalize(v);
    return u ? *u : fallback;
}

template <class Real> bool isFinite(const Vec3T<Real>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Any unit vector perpendicular to the unit vector a (used to build frames).
template <class Real>
Vec3T<Real> anyPerpendicular(const Vec3T<Real>& a) {
    const Vec3T<Real> helper = std::abs(a.x) < Real(0.9) ? Vec3T<Real>(1, 0, 0) : Vec3T<Real>(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

}  // namespace lightlab
