#pragma once
/// \file geometry.hpp
/// The analytic shapes scenes are built from, and ray intersection with them.
#include <optional>
#include <string>
#include <variant>

#include "lightlab/camera.hpp"
#include "lightlab/material.hpp"

namespace lightlab {

struct Sphere {
    Point3 center{0, 0, 0};
    double radius = 1;
};
/// An infinite plane (or, with halfSize > 0, a square of side 2·halfSize around `point`).
/// Two-sided: the normal returned faces the side the ray came from.
struct Plane {
    Point3 point{0, 0, 0};
    Vec3 normal{0, 1, 0};
    double halfSize = 0;
};
/// An axis-aligned box.
struct Box {
    Point3 center{0, 0, 0};
    Vec3 size{1, 1, 1};
};

using Shape = std::variant<Sphere, Plane, Box>;

struct SceneObject {
    std::string name;
    Shape shape;
    Material material;
};

std::string_view shapeName(const Shape&);

struct Hit {
    double t = 0;     ///< distance along the ray
    Point3 position;  ///< x
    Vec3 normal;      ///< n, unit: outward where the ray enters a solid, inward where it leaves it
                      ///< (camera inside a sphere or box); for a plane toward the ray's side
};

/// Closest hit with t > tMin, if any.
std::optional<Hit> intersect(const Shape&, const Ray&, double tMin = 1e-9);
/// The outward normal of a shape at a point on (or near) it.
Vec3 normalAt(const Shape&, const Point3&);

}  // namespace lightlab
