#pragma once
/// \file area_irradiance.hpp
/// The closed-form reference of an area light's diffuse term. A surface point x with unit normal n
/// receives from a light of uniform radiance L the irradiance
///     E(x) = L · ∫ max(0, n·ω) dω      (over the directions ω from x that see the light's emitting side),
/// the light's "projected solid angle" (π times the form factor). The lecture's diffuse term of the
/// light is then r_d ∘ L · (projected solid angle) — the sum over its point emitters f_k r_d max(0, n·l_k)
/// in the limit of infinitely many.
///   - Polygons (and rectangles): clip the polygon to the horizon n·(y − x) ≥ 0, then Lambert's formula
///     ∫ ω dω = ½ Σ_i Θ_i Γ_i (Θ_i the angle edge i subtends at x, Γ_i the unit normal of the plane
///     through x and the edge), so the projected solid angle is ½ |Σ_i Θ_i n·Γ_i|.
///   - Disks: the same boundary integral ½ ∮ (p × dp)/|p|² with the circle's arc done in closed form
///     (integrals of 1, cos t, sin t over A + B cos(t − t0)), plus the chord where the horizon cuts it.
#include <vector>

#include "lightlab/lights/area_light.hpp"

namespace lightlab {

/// ∫ max(0, n·ω) dω over the light's emitting side as seen from x (E22; 0 behind a one-sided light).
double projectedSolidAngle(const AreaLight&, const Vec3& x, const Vec3& n);

/// The same for a convex planar polygon given by its vertices relative to x (either winding);
/// both of its sides count.
double polygonProjectedSolidAngle(const std::vector<Vec3>& verticesFromX, const Vec3& n);
/// The same for a disk: centre relative to x, unit normal, radius; both of its sides count.
double diskProjectedSolidAngle(const Vec3& centerFromX, const Vec3& diskNormal, double radius, const Vec3& n);

/// The solid angle Ω of a convex planar polygon seen from x (sum of its fan triangles, Van Oosterom
/// and Strackee's formula tan(Ω/2) = |a·(b×c)| / (1 + a·b + b·c + c·a) for unit a, b, c).
double polygonSolidAngle(const std::vector<Vec3>& verticesFromX);

/// Whether x sees the emitting side of the light (the front, or either side when two-sided; never
/// a point in the light's plane).
bool seesEmittingSide(const AreaLight&, const Vec3& x);

}  // namespace lightlab
