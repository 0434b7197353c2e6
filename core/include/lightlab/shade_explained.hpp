#pragma once
/// \file shade_explained.hpp
/// The explained path: one point in, every vector and term out. Readable scalar code; the double
/// instantiation is LightLab's accuracy reference, the float one shows what float costs.
#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab {

/// A point to shade: position, normal (need not be unit: it is normalised) and its material.
template <class Real> struct SurfacePointT {
    Vec3T<Real> x{0, 0, 0};
    Vec3T<Real> n{0, 0, 1};
    Material material;
};

/// e at x for the scene's camera (E5): toward the camera (local) or its backward axis (infinite).
template <class Real> Vec3T<Real> eyeDirection(const Camera&, const Vec3T<Real>& x);

/// Shade one point with all of the scene's lights (E16).
/// Throws std::invalid_argument if the normal has no direction (zero, NaN).
template <class Real> ShadeResultT<Real> shadeExplained(const Scene&, const SurfacePointT<Real>&);

/// Shade one point with an explicitly given e (used by the 2D cross-section and the graders).
template <class Real>
ShadeResultT<Real> shadeExplainedWithEye(const Scene&, const SurfacePointT<Real>&, const Vec3T<Real>& e);

/// The terms of one light alone (a building block of the above; the lab's step-through uses it).
template <class Real>
LightTermsT<Real> shadeOneLight(const Scene&, int lightIndex, const Vec3T<Real>& x, const Vec3T<Real>& n,
                                const Vec3T<Real>& e, const Material&);

}  // namespace lightlab
