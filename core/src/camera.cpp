#include "lightlab/camera.hpp"

#include <cmath>
#include <numbers>

namespace lightlab {

Vec3 Camera::forward() const { return normalizeOr(target - position, Vec3(0, 0, -1)); }

namespace {
/// The camera's right and true-up axes (an orthonormal frame with forward).
void cameraFrame(const Camera& c, Vec3& right, Vec3& trueUp) {
    const Vec3 f = c.forward();
    right = normalizeOr(glm::cross(f, c.up), anyPerpendicular(f));
    trueUp = glm::cross(right, f);
}
}  // namespace

Ray Camera::rayThroughPixel(double px, double py, int width, int height) const {
    Vec3 right, trueUp;
    cameraFrame(*this, right, trueUp);
    const double aspect = double(width) / double(height);
    // Normalised image coordinates in [-1, 1], y up; (px, py) is a pixel position, centres at +0.5.
    const double sx = (2.0 * px / width - 1.0) * aspect;
    const double sy = 1.0 - 2.0 * py / height;
    if (projection == Projection::Orthographic) {
        const double halfHeight = orthoHeight / 2;
        return {position + right * (sx * halfHeight) + trueUp * (sy * halfHeight), forward()};
    }
    const double tanHalf = std::tan(fovDeg * std::numbers::pi / 360.0);
    const Vec3 dir = forward() + right * (sx * tanHalf) + trueUp * (sy * tanHalf);
    // |dir| ≥ 1 (forward is unit and perpendicular to the rest), but normalise guarded anyway: a camera
    // built in code with a NaN field must not spread NaN silently (docs/numerics.md).
    return {position, normalizeOr(dir, forward())};
}

bool Camera::projectToPixel(const Point3& p, int width, int height, double& px, double& py) const {
    Vec3 right, trueUp;
    cameraFrame(*this, right, trueUp);
    const Vec3 d = p - position;
    const double depth = glm::dot(d, forward());
    const double aspect = double(width) / double(height);
    double sx, sy;
    if (projection == Projection::Orthographic) {
        sx = glm::dot(d, right) / (orthoHeight / 2);
        sy = glm::dot(d, trueUp) / (orthoHeight / 2);
    } else {
        if (depth <= 1e-9) return false;
        const double tanHalf = std::tan(fovDeg * std::numbers::pi / 360.0);
        sx = glm::dot(d, right) / (depth * tanHalf);
        sy = glm::dot(d, trueUp) / (depth * tanHalf);
    }
    px = (sx / aspect + 1.0) * width / 2.0;
    py = (1.0 - sy) * height / 2.0;
    return true;
}

}  // namespace lightlab
