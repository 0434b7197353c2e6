#include "lightlab/photometry/polar_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lightlab {

namespace {
constexpr double kRadians = std::numbers::pi / 180.0;
}

double PolarPoint::x() const { return intensity * std::sin(angleDeg * kRadians); }
double PolarPoint::y() const { return -intensity * std::cos(angleDeg * kRadians); }

PolarSection polarSection(const GoniometricTable& table, double phiDeg, int steps) {
    steps = std::max(steps, 4);
    PolarSection section;
    section.phiDeg = phiDeg;
    section.points.reserve(std::size_t(steps) + 1);
    for (int k = 0; k <= steps; ++k) {
        const double angle = -180.0 + 360.0 * k / steps;
        // Right of the axis (angle ≥ 0) lies the half-plane φ, left of it the half-plane φ + 180°.
        const double theta = std::abs(angle);
        const double phi = angle >= 0 ? phiDeg : phiDeg + 180.0;
        const double i = table.sample(theta, std::fmod(std::fmod(phi, 360.0) + 360.0, 360.0));
        section.points.push_back({angle, i});
        section.maxIntensity = std::max(section.maxIntensity, i);
    }
    return section;
}

DistributionMesh distributionMesh(const GoniometricTable& table, int thetaSteps, int phiSteps) {
    DistributionMesh mesh;
    mesh.thetaSteps = std::max(thetaSteps, 2);
    mesh.phiSteps = std::max(phiSteps, 3);
    for (int i = 0; i <= mesh.thetaSteps; ++i) {
        const double theta = 180.0 * i / mesh.thetaSteps;
        for (int j = 0; j <= mesh.phiSteps; ++j) {
            const double phi = 360.0 * j / mesh.phiSteps;
            const Vec3 d(std::sin(theta * kRadians) * std::cos(phi * kRadians),
                         std::sin(theta * kRadians) * std::sin(phi * kRadians), std::cos(theta * kRadians));
            const double intensity = table.sample(theta, std::min(phi, 360.0));
            mesh.directions.push_back(d);
            mesh.intensity.push_back(intensity);
            mesh.points.push_back(intensity * d);
            mesh.maxIntensity = std::max(mesh.maxIntensity, intensity);
        }
    }
    return mesh;
}

Vec3 lightFrameToWorld(const GoniometricLight& light, const Vec3& local) {
    return local.x * light.phiZero + local.y * glm::cross(light.axis, light.phiZero) + local.z * light.axis;
}

}  // namespace lightlab
