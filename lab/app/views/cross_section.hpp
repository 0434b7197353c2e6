#pragma once
/// \file cross_section.hpp
/// The 2D cross-section (the lecture's figures): the plane through the pinned point x spanned by n and
/// e (or n and l). This file is view geometry only -- a frame for the plane, the surface's curve in
/// it, moving directions within it -- plus the reflection lobe, whose values come from core
/// (shadeOneLight / shadeExplainedWithEye with e swept through the plane).
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "lightlab/geometry.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::lab {

/// An orthonormal frame of the plane: u (the plot's x axis, tangent to the surface), n (the plot's y
/// axis, the normal) and b = u × n (the plane's own normal, "out of the page").
struct PlaneFrame {
    Point3 origin{0, 0, 0};
    Vec3 u{1, 0, 0}, n{0, 1, 0}, b{0, 0, -1};
};

/// The plane through x spanned by n and `along` (e or l). When `along` is parallel to n, any tangent.
PlaneFrame makePlaneFrame(const Point3& x, const Vec3& n, const Vec3& along);
/// The in-plane components (u, n) of a direction.
glm::dvec2 toPlane(const PlaneFrame&, const Vec3& direction);
/// The component out of the plane (b), i.e. the sine of the angle between the direction and the plane.
double outOfPlane(const PlaneFrame&, const Vec3& direction);
/// A unit direction with in-plane part along `inPlane` and out-of-plane component `out` (kept, so
/// dragging a light in the plot does not flatten it into the plane).
Vec3 fromPlane(const PlaneFrame&, const glm::dvec2& inPlane, double out);

/// The surface's cut with the plane, as polylines in plane coordinates (relative to x), limited to
/// the disc of radius `extent` around x. Closed curves repeat their first point.
std::vector<std::vector<glm::dvec2>> surfaceCurve(const Shape&, const PlaneFrame&, double extent);

/// One direction of the polar plot: α from n toward +u, and what the surface sends that way (Rec. 709
/// luminance of core's diffuse and specular RGB).
struct LobeSample {
    double angleDeg = 0;
    Vec3 direction{0, 0, 1};
    double diffuse = 0, specular = 0;
    double total() const { return diffuse + specular; }
};

/// The reflection lobe in the plane: e swept from −90° to +90° around n in `count` steps. light = −1
/// sums all lights (shadeExplainedWithEye), else one light (shadeOneLight). Ambient is left out: it
/// does not depend on direction.
std::vector<LobeSample> sampleLobe(const Scene&, const SurfacePointT<double>&, const PlaneFrame&, int light, int count);

/// The lecture's "same model? almost": the Phong lobe (r·e)^p and the Blinn-Phong lobe (n·h)^q with
/// q = 4p (E14/E15) at the same point, in the same plane, through the same sampleLobe. p is the
/// material's exponent when the scene uses Phong, a quarter of it when the scene uses Blinn-Phong.
struct LobeComparison {
    double p = 0, q = 0;
    std::vector<LobeSample> phong, blinnPhong;
};
/// Empty lobes for the Lambert model (it has no specular lobe).
LobeComparison compareLobes(const Scene&, const SurfacePointT<double>&, const PlaneFrame&, int light, int count);

}  // namespace lightlab::lab
