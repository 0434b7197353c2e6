#include "lightlab/geometry.hpp"

#include <cmath>
#include <limits>

namespace lightlab {

namespace {
template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

std::optional<Hit> intersectSphere(const Sphere& s, const Ray& ray, double tMin) {
    // |o + t d − c|² = R², d unit: t² + 2 b t + c = 0 with b = d·(o − c). The form
    // t = −b ± sqrt(b² − c) loses digits when the sphere is far; we use the distance of the
    // closest approach instead (Ray Tracing Gems ch. 7), stable for large t.
    const Vec3 oc = ray.origin - s.center;
    const double b = glm::dot(oc, ray.direction);
    const Vec3 perpendicular = oc - b * ray.direction;
    const double discriminant = s.radius * s.radius - glm::dot(perpendicular, perpendicular);
    if (discriminant < 0) return std::nullopt;
    const double root = std::sqrt(discriminant);
    const double roots[2] = {-b - root, -b + root};  // where the ray enters, where it leaves
    for (int k = 0; k < 2; ++k) {
        const double t = roots[k];
        if (t > tMin) {
            Hit hit;
            hit.t = t;
            hit.position = ray.origin + t * ray.direction;
            hit.normal = normalizeOr(hit.position - s.center, -ray.direction);
            // The ray leaves the sphere here: the camera is inside. The wall it sees faces inward, so
            // a light inside lights it (docs/numerics.md, "Camera inside a sphere").
            if (k == 1) hit.normal = -hit.normal;
            return hit;
        }
    }
    return std::nullopt;
}

std::optional<Hit> intersectPlane(const Plane& p, const Ray& ray, double tMin) {
    const double denom = glm::dot(p.normal, ray.direction);
    if (std::abs(denom) < 1e-15) return std::nullopt;
    const double t = glm::dot(p.point - ray.origin, p.normal) / denom;
    if (!(t > tMin)) return std::nullopt;
    Hit hit;
    hit.t = t;
    hit.position = ray.origin + t * ray.direction;
    if (p.halfSize > 0) {
        const Vec3 u = anyPerpendicular(p.normal), v = glm::cross(p.normal, u);
        const Vec3 d = hit.position - p.point;
        if (std::abs(glm::dot(d, u)) > p.halfSize || std::abs(glm::dot(d, v)) > p.halfSize) return std::nullopt;
    }
    hit.normal = denom < 0 ? p.normal : -p.normal;  // two-sided: face the viewer's side
    return hit;
}

std::optional<Hit> intersectBox(const Box& b, const Ray& ray, double tMin) {
    const Vec3 lo = b.center - b.size * 0.5, hi = b.center + b.size * 0.5;
    double tNear = -std::numeric_limits<double>::infinity(), tFar = std::numeric_limits<double>::infinity();
    int nearAxis = 0, farAxis = 0;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(ray.direction[a]) < 1e-300) {
            if (ray.origin[a] < lo[a] || ray.origin[a] > hi[a]) return std::nullopt;
            continue;
        }
        double t0 = (lo[a] - ray.origin[a]) / ray.direction[a], t1 = (hi[a] - ray.origin[a]) / ray.direction[a];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) {
            tNear = t0;
            nearAxis = a;
        }
        if (t1 < tFar) {
            tFar = t1;
            farAxis = a;
        }
    }
    if (tNear > tFar) return std::nullopt;
    double t = tNear;
    int axis = nearAxis;
    bool leaving = false;
    if (!(t > tMin)) {
        t = tFar;
        axis = farAxis;
        leaving = true;
    }
    if (!(t > tMin)) return std::nullopt;
    Hit hit;
    hit.t = t;
    hit.position = ray.origin + t * ray.direction;
    Vec3 n(0);
    n[axis] = hit.position[axis] > b.center[axis] ? 1 : -1;
    // Leaving the box (the camera inside): the inner wall faces inward, like the sphere's.
    hit.normal = leaving ? -n : n;
    return hit;
}
}  // namespace

std::string_view shapeName(const Shape& s) {
    return std::visit(Overloaded{[](const Sphere&) { return std::string_view("sphere"); },
                                 [](const Plane&) { return std::string_view("plane"); },
                                 [](const Box&) { return std::string_view("box"); }},
                      s);
}

std::optional<Hit> intersect(const Shape& shape, const Ray& ray, double tMin) {
    return std::visit(Overloaded{[&](const Sphere& s) { return intersectSphere(s, ray, tMin); },
                                 [&](const Plane& p) { return intersectPlane(p, ray, tMin); },
                                 [&](const Box& b) { return intersectBox(b, ray, tMin); }},
                      shape);
}

Vec3 normalAt(const Shape& shape, const Point3& x) {
    return std::visit(Overloaded{[&](const Sphere& s) { return normalizeOr(x - s.center, Vec3(0, 0, 1)); },
                                 [&](const Plane& p) { return p.normal; },
                                 [&](const Box& b) {
                                     const Vec3 d = (x - b.center) / (b.size * 0.5);
                                     int axis = 0;
                                     for (int a = 1; a < 3; ++a)
                                         if (std::abs(d[a]) > std::abs(d[axis])) axis = a;
                                     Vec3 n(0);
                                     n[axis] = d[axis] >= 0 ? 1 : -1;
                                     return n;
                                 }},
                      shape);
}

}  // namespace lightlab
