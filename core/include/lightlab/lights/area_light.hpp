#pragma once
/// \file area_light.hpp
/// Area light (seed: "Area light source"): a rectangle emitting uniformly, i.e. with one radiance L
/// over its surface and its (front) hemisphere. It is evaluated as the superposition of many small
/// point emitters: sample k at y_k with area A/N delivers f_k = L · cos θ'_k · (A/N) / d_k²,
/// θ'_k the angle between the light's normal and the direction to x. Shrunk to a tiny square it
/// becomes a point light of intensity I(θ') = L · A · cos θ' (tested).
#include <vector>

#include "lightlab/lights/incident.hpp"

namespace lightlab {

struct AreaLight {
    Point3 center{0, 0, 0};
    Vec3 edgeU{1, 0, 0};        ///< one full edge of the rectangle
    Vec3 edgeV{0, 1, 0};        ///< the other full edge; the front faces cross(edgeU, edgeV)
    Color radiance{1, 1, 1};    ///< L, linear RGB
    int samples = 16;           ///< N, rounded up to a k × k stratified grid
    bool twoSided = false;

    Vec3 normal() const;        ///< unit, the front side
    double area() const;
};

/// The N stratified samples of the light as seen from x, each like a point light: its own l,
/// distance and f_k. Deterministic (the same jitter for every x), so images do not flicker.
template <class Real> std::vector<IncidentT<Real>> sampleIncidents(const AreaLight&, const Vec3T<Real>& x);

}  // namespace lightlab
