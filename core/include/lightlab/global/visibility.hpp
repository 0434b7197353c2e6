#pragma once
/// \file visibility.hpp
/// Shadows: whether the scene's objects block the way from a surface point to a light (E35, E36).
#include "lightlab/photometry/random.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::global {

/// Whether any object of the scene intersects the ray from `origin` in the unit direction `direction`
/// at a distance in (0, maxDistance) (∞: anywhere along the ray).
bool occluded(const Scene&, const Point3& origin, const Vec3& direction, double maxDistance);

/// A point a little off the surface point x along the normal n, on the side of `toward`, so that a ray
/// leaving it does not hit the surface it starts on (docs/global.md#offsets).
Point3 offsetOrigin(const Point3& x, const Vec3& n, const Vec3& toward);

/// V_j(x), the visibility of light j from the surface point x with unit normal n, in [0, 1]:
/// point, spot, goniometric: 1 or 0 by one shadow ray toward the light's position (E35);
/// directional: one shadow ray along l, blocked by anything (E35);
/// area: the fraction of `areaSamples` stratified points on the light that x sees (E36), jittered
/// from `random`. A disabled light has visibility 1 (it delivers nothing anyway).
double lightVisibility(const Scene&, int lightIndex, const Point3& x, const Vec3& n, int areaSamples,
                       SampleSequence& random);

}  // namespace lightlab::global
