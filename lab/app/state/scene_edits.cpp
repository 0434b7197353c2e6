#include "app/state/scene_edits.hpp"

#include <string>

namespace lightlab::lab {

std::optional<LightType> parseLightType(std::string_view s) {
    if (s == "point") return LightType::Point;
    if (s == "directional") return LightType::Directional;
    if (s == "spot") return LightType::Spot;
    if (s == "goniometric") return LightType::Goniometric;
    if (s == "area") return LightType::Area;
    return std::nullopt;
}

Light newLight(LightType type, const Scene& scene) {
    Light light;
    // Up and toward the camera from the target, so the new light shows on the visible side.
    const Vec3 towardCamera = normalizeOr(scene.camera.position - scene.camera.target, Vec3(0, 0, 1));
    const Point3 above = scene.camera.target + towardCamera * 2.0 + normalizeOr(scene.camera.up, Vec3(0, 1, 0)) * 2.0;
    const Vec3 aim = normalizeOr(scene.camera.target - above, Vec3(0, -1, 0));
    switch (type) {
        case LightType::Point: light.source = PointLight{above, {0.8, 0.8, 0.8}, {1, 0, 0}}; break;
        case LightType::Directional: light.source = DirectionalLight{-aim, {0.8, 0.8, 0.8}}; break;
        case LightType::Spot: light.source = SpotLight{above, aim, 25, 10, {1, 1, 1}, {1, 0, 0}}; break;
        case LightType::Goniometric: {
            GoniometricLight g;
            g.position = above;
            g.axis = aim;
            g.phiZero = anyPerpendicular(aim);
            g.intensity = {1, 1, 1};
            // A downlight: brightest along the axis, nothing beyond 90°.
            g.table.thetaDeg = {0, 30, 60, 90};
            g.table.phiDeg = {0};
            g.table.values = {1.0, 0.8, 0.35, 0.0};
            light.source = g;
            break;
        }
        case LightType::Area: {
            AreaLight a;
            a.shape = AreaShape::Rectangle;
            a.center = above;
            a.edgeU = anyPerpendicular(aim);
            a.edgeV = glm::cross(aim, a.edgeU);  // front = cross(u, v) = aim: faces the target
            a.radiance = {1, 1, 1};
            a.samples = 16;
            light.source = a;
            break;
        }
    }
    static const char* names[] = {"point", "sun", "spot", "gonio", "area"};
    light.name = std::string(names[int(type)]) + std::to_string(scene.lights.size() + 1);
    return light;
}

}  // namespace lightlab::lab
