// Shadow rays (E35) and an area light's visible fraction (E36).
#include "lightlab/global/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lightlab/photometry/area_sampling.hpp"

namespace lightlab::global {

bool occluded(const Scene& scene, const Point3& origin, const Vec3& direction, double maxDistance) {
    const Ray ray{origin, direction};
    for (const SceneObject& object : scene.objects) {
        const auto hit = intersect(object.shape, ray);
        if (hit && hit->t < maxDistance) return true;
    }
    return false;
}

Point3 offsetOrigin(const Point3& x, const Vec3& n, const Vec3& toward) {
    // Relative to the point's magnitude: a fixed offset vanishes in the rounding of a far point
    // (docs/global.md#offsets).
    const double scale = 1 + std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    const double side = glm::dot(n, toward) < 0 ? -1.0 : 1.0;
    return x + (side * 1e-7 * scale) * n;
}

namespace {

/// One shadow ray toward a point at `target` (E35): 1 if nothing lies between, else 0.
double visibilityToward(const Scene& scene, const Point3& x, const Vec3& n, const Point3& target) {
    const Vec3 toTarget = target - x;
    const double distance = glm::length(toTarget);
    if (!(distance > 0)) return 1;
    const Vec3 l = toTarget / distance;
    const Point3 origin = offsetOrigin(x, n, l);
    return occluded(scene, origin, l, glm::length(target - origin)) ? 0.0 : 1.0;
}

/// The fraction of k × k jittered strata of the light's area that x sees (E36).
double areaVisibility(const Scene& scene, const AreaLight& light, const Point3& x, const Vec3& n, int samples,
                      SampleSequence& random) {
    const int k = std::max(1, int(std::ceil(std::sqrt(double(samples)))));
    double seen = 0;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            const double u = (i + random.next()) / k, v = (j + random.next()) / k;
            seen += visibilityToward(scene, x, n, pointOnAreaLight(light, u, v));
        }
    return seen / double(k * k);
}

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

double lightVisibility(const Scene& scene, int lightIndex, const Point3& x, const Vec3& n, int areaSamples,
                       SampleSequence& random) {
    const Light& light = scene.lights.at(std::size_t(lightIndex));
    if (!light.enabled) return 1;
    return std::visit(
        Overloaded{
            [&](const DirectionalLight& d) {
                const Point3 origin = offsetOrigin(x, n, d.direction);
                return occluded(scene, origin, d.direction, std::numeric_limits<double>::infinity()) ? 0.0 : 1.0;
            },
            [&](const AreaLight& a) { return areaVisibility(scene, a, x, n, areaSamples, random); },
            [&](const auto& pointLike) { return visibilityToward(scene, x, n, pointLike.position); },
        },
        light.source);
}

}  // namespace lightlab::global
