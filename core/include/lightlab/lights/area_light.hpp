#pragma once
/// \file area_light.hpp
/// Area light (E21, E22): a rectangle, disk or convex polygon emitting uniformly,
/// i.e. with one radiance L over its surface and its front hemisphere (both, if two-sided).
/// What it delivers is a superposition of small point emitters: a patch dA at y emits toward x the
/// intensity L · cos θ' · dA (θ' between the light's normal and the direction to x), so the diffuse
/// term is r_d ∘ L · ∫ max(0, n·l) dω over the light as seen from x (the "projected solid angle").
/// That integral has a closed form (photometry/area_irradiance.hpp); the specular term is estimated
/// from samples (photometry/area_sampling.hpp). Shrunk to a point it becomes a light of intensity
/// I(θ') = L · A · cos θ' (a spot with exponent 1 and cutoff 90°; tested).
#include <string_view>
#include <vector>

#include "lightlab/lights/incident.hpp"

namespace lightlab {

enum class AreaShape { Rectangle, Disk, Polygon };
/// "rectangle", "disk", "polygon" (the scene file's `shape`).
std::string_view toString(AreaShape);

/// How a term of an area light is computed (docs/photometry.md, "Estimators").
enum class AreaEstimator {
    ClosedForm,  ///< the exact projected solid angle (diffuse only): Lambert's polygon formula, the disk's arc integral
    Stratified,  ///< k × k jittered strata over the light's area (k = ⌈√N⌉)
    UniformArea,  ///< N independent points, uniform over the area: weight A cos θ' / (N d²)
    SolidAngle,   ///< N independent directions, uniform over the solid angle the light subtends: weight Ω / N
};
/// "closed-form", "stratified", "uniform", "solid-angle" (the scene file's `estimator` values).
std::string_view toString(AreaEstimator);

struct AreaLight {
    AreaShape shape = AreaShape::Rectangle;
    Point3 center{0, 0, 0};    ///< rectangle, disk: the centre; polygon: the vertices' mean (what dragging moves)
    Vec3 edgeU{1, 0, 0};       ///< rectangle: one full edge
    Vec3 edgeV{0, 1, 0};       ///< rectangle: the other full edge; the front faces cross(edgeU, edgeV)
    Vec3 diskNormal{0, 0, 1};  ///< disk: unit, the front side
    double radius = 0.5;       ///< disk
    std::vector<Vec3>
        polygonOffsets;       ///< polygon: vertices − center, convex, planar, counter-clockwise seen from the front
    Color radiance{1, 1, 1};  ///< L, linear RGB
    int samples = 16;         ///< N for the sampled terms (stratified: rounded up to k × k)
    bool twoSided = false;
    AreaEstimator diffuseEstimator = AreaEstimator::Stratified;
    AreaEstimator specularEstimator = AreaEstimator::Stratified;  ///< never ClosedForm

    Vec3 normal() const;  ///< unit, the front side
    double area() const;
    /// The corners (rectangle: center ± edgeU/2 ± edgeV/2, counter-clockwise seen from the front;
    /// polygon: its vertices); empty for a disk.
    std::vector<Point3> corners() const;
    /// Two unit vectors spanning the light's plane with cross(first, second) = normal().
    void tangents(Vec3& first, Vec3& second) const;
};

/// Its total flux (E23): Φ = π L A one-sided, 2π L A two-sided (a uniform, Lambertian emitter).
Color emittedFlux(const AreaLight&);

/// The light's samples (E21: its `samples` and `specularEstimator`; for a sampled diffuse term its
/// `diffuseEstimator`) as seen from x, each like a point light: its own l, distance and f_k = L · w_k,
/// w_k its weight in the estimate of ∫ … dω. Deterministic (fixed random numbers), so images do not flicker.
template <class Real> std::vector<IncidentT<Real>> sampleIncidents(const AreaLight&, const Vec3T<Real>& x);
/// The same for an explicitly chosen sampling estimator (not ClosedForm).
template <class Real>
std::vector<IncidentT<Real>> sampleIncidents(const AreaLight&, const Vec3T<Real>& x, AreaEstimator);

}  // namespace lightlab
