#pragma once
/// \file area_sampling.hpp
/// Sampling estimators of an area light (docs/photometry.md, "Estimators"). Each returns points y_k
/// on the light with weights w_k such that Σ_k w_k g(l_k) estimates ∫ g(ω) dω over the directions that
/// see the light's emitting side, for any g — the diffuse term uses g = max(0, n·l), the specular term
/// g = the Phong or Blinn-Phong factor. The closed form (area_irradiance.hpp) is the reference.
#include <cstdint>
#include <vector>

#include "lightlab/lights/area_light.hpp"

namespace lightlab {

/// Why a sample adds nothing.
enum class AreaSampleStatus {
    Emits,        ///< x sees the emitting side at y: w > 0
    BackOfLight,  ///< x sees the back of a one-sided light: w = 0
    MissedLight,  ///< a direction of the disk's bounding cone that misses the disk: w = 0
};

struct AreaSample {
    Point3 y;             ///< the point on the light
    Vec3 l{0, 0, 1};      ///< unit, from x toward y
    double distance = 0;  ///< |y − x|
    double weight = 0;    ///< w_k (per unit radiance): f_k = L · w_k is what the sample delivers
    AreaSampleStatus status = AreaSampleStatus::Emits;
    /// This sample's share of the diffuse estimate: w_k · max(0, n·l_k) (0 below the horizon).
    double diffuseWeight(const Vec3& n) const;
};

/// The samples of `estimator` (not ClosedForm) for the point x, from the random sequence `seed`:
///   Stratified   k × k jittered strata of the light's area (k = ⌈√count⌉), w = A cos θ' / (k² d²)
///   UniformArea  count independent uniform points on the area,           w = A cos θ' / (count d²)
///   SolidAngle   count directions uniform in the light's solid angle Ω (polygons: Arvo's spherical
///                triangle sampling on a fan; disks: uniform in the disk's bounding cone, a direction
///                that misses the disk weighs 0), w = Ω / count
/// θ' is the angle between the light's normal and the direction from y to x (|cos θ'| if two-sided).
/// The shading path calls this with seed 0 for every x, so the pattern is fixed and images are smooth.
std::vector<AreaSample> sampleAreaLight(const AreaLight&, const Vec3& x, AreaEstimator estimator, int count,
                                        std::uint64_t seed = 0);

/// The stratified estimator with its jitter given instead of drawn (E21; exercise ex13's contract):
/// the sample of stratum (i, j), 0 ≤ i, j < k, lies at (u, v) = ((i + jitter[2(ik + j)]) / k,
/// (j + jitter[2(ik + j) + 1]) / k) of the unit square, w = A cos θ' / (k² d²). `jitter` holds 2 k²
/// numbers in [0, 1].
std::vector<AreaSample> stratifiedSamples(const AreaLight&, const Vec3& x, int k, const std::vector<double>& jitter);

/// Σ_k w_k max(0, n·l_k) (E21): the estimate of projectedSolidAngle(light, x, n).
double estimateProjectedSolidAngle(const std::vector<AreaSample>&, const Vec3& n);

/// The estimator the shading path samples with for this light (for the lab): its diffuse estimator
/// when that is a sampler, else its specular estimator.
AreaEstimator samplingEstimatorOf(const AreaLight&);

/// For the lab's pinned pixel: the very points (and weights) the explained path uses for the light at x.
std::vector<AreaSample> areaLightSamplePoints(const AreaLight&, const Vec3& x);

/// A point on the light from (u1, u2) in the unit square, uniformly over its area (rectangle: affine;
/// disk: Shirley and Chiu's concentric map; polygon: a fan triangle chosen by area, then the
/// square-root map). Measure-preserving, so strata of the square are strata of the light.
Point3 pointOnAreaLight(const AreaLight&, double u1, double u2);

}  // namespace lightlab
