#include "app/views/view_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab::lab {

namespace {
double radians(double deg) { return deg * std::numbers::pi / 180.0; }

/// Rodrigues' rotation of v about the unit axis k.
Vec3 rotate(const Vec3& v, const Vec3& k, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1 - c);
}
}  // namespace

void orbitCamera(Camera& camera, double yawDeg, double pitchDeg) {
    const Vec3 up = normalizeOr(camera.up, Vec3(0, 1, 0));
    Vec3 offset = camera.position - camera.target;
    const double distance = glm::length(offset);
    if (!(distance > 0)) return;
    offset = rotate(offset, up, radians(-yawDeg));
    const Vec3 right = normalizeOr(glm::cross(-offset, up), anyPerpendicular(up));
    // Limit the pitch so the view direction never becomes parallel to up.
    const double elevation = std::asin(std::clamp(glm::dot(offset / distance, up), -1.0, 1.0));
    const double limit = radians(88);
    const double newElevation = std::clamp(elevation + radians(pitchDeg), -limit, limit);
    offset = rotate(offset, right, -(newElevation - elevation));
    camera.position = camera.target + normalizeOr(offset, camera.backward()) * distance;
}

void zoomCamera(Camera& camera, double factor) {
    if (!(factor > 0)) return;
    if (camera.projection == Projection::Orthographic) {
        camera.orthoHeight = std::clamp(camera.orthoHeight * factor, 0.01, 1e6);
        return;
    }
    const Vec3 offset = camera.position - camera.target;
    const double distance = std::clamp(glm::length(offset) * factor, 0.05, 1000.0);
    camera.position = camera.target + normalizeOr(offset, camera.backward()) * distance;
}

Point3 gizmoAnchor(const Camera& camera, const Light& light) {
    if (auto* d = std::get_if<DirectionalLight>(&light.source)) {
        // A third of the way from the target to the camera's distance keeps the sun marker in view.
        const double distance = glm::length(camera.position - camera.target);
        const double visibleHalfHeight = camera.projection == Projection::Orthographic
                                             ? camera.orthoHeight / 2
                                             : distance * std::tan(radians(camera.fovDeg) / 2);
        return camera.target + d->direction * (0.8 * visibleHalfHeight);
    }
    return lightPositionOrDirection(light);
}

Point3 pointUnderPixelAtDepthOf(const Camera& camera, double px, double py, int width, int height,
                                const Point3& reference) {
    const Ray ray = camera.rayThroughPixel(px, py, width, height);
    const Vec3 forward = camera.forward();
    const double depth = glm::dot(reference - ray.origin, forward);
    const double along = glm::dot(ray.direction, forward);
    if (!(std::abs(along) > 1e-9)) return reference;
    return ray.origin + ray.direction * (depth / along);
}

void dragLightToPixel(Scene& scene, int lightIndex, double px, double py, int width, int height) {
    if (lightIndex < 0 || lightIndex >= int(scene.lights.size())) return;
    Light& light = scene.lights[std::size_t(lightIndex)];
    const Point3 anchor = gizmoAnchor(scene.camera, light);
    const Point3 moved = pointUnderPixelAtDepthOf(scene.camera, px, py, width, height, anchor);
    if (std::holds_alternative<DirectionalLight>(light.source)) {
        setLightPositionOrDirection(light, moved - scene.camera.target);  // normalised there
    } else {
        setLightPositionOrDirection(light, moved);
    }
}

}  // namespace lightlab::lab
