#include "app/views/inset_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab::lab {

InsetView insetView(const Camera& camera, double yawDeg, double pitchDeg) {
    const double yaw = yawDeg * std::numbers::pi / 180.0;
    const double pitch = std::clamp(pitchDeg, -85.0, 85.0) * std::numbers::pi / 180.0;
    const Vec3 f0 = camera.forward();
    const Vec3 up0 = normalizeOr(camera.up - f0 * glm::dot(camera.up, f0), anyPerpendicular(f0));
    const Vec3 right0 = glm::cross(f0, up0);
    // Yaw about up0, then pitch about the turned right vector.
    const Vec3 fYaw = f0 * std::cos(yaw) + right0 * std::sin(yaw);
    const Vec3 rightYaw = glm::cross(fYaw, up0);
    InsetView v;
    v.forward = normalizeOr(fYaw * std::cos(pitch) - up0 * std::sin(pitch), f0);
    v.right = normalizeOr(rightYaw, right0);
    v.up = glm::cross(v.right, v.forward);
    return v;
}

glm::dvec2 projectInset(const InsetView& v, const Vec3& d) { return {glm::dot(d, v.right), glm::dot(d, v.up)}; }

}  // namespace lightlab::lab
