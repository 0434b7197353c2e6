#include "app/views/light_plots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lightlab/lights/spot_light.hpp"

namespace lightlab::lab {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

/// Whether the table's own φ entries include the light-frame half-plane φ (mod 360°), asked at θ = 90°
/// (the table's coordinates of the direction, core's tableCoordinates: a type C table counts C the
/// other way round).
bool isTablePlane(const GoniometricTable& table, double phiDeg) {
    double theta = 0, tablePhi = 0;
    table.tableCoordinates(90.0, phiDeg, theta, tablePhi);
    for (double p : table.phiDeg) {
        const double d = std::fmod(std::abs(p - tablePhi), 360.0);
        if (std::min(d, 360.0 - d) < 1e-9) return true;
    }
    // A table with one φ entry is the same in every half-plane.
    return table.phiDeg.size() == 1;
}
}  // namespace

int shownSpotLight(const Scene& scene, int selected) {
    if (selected >= 0 && selected < int(scene.lights.size()) &&
        std::holds_alternative<SpotLight>(scene.lights[std::size_t(selected)].source))
        return selected;
    for (int i = 0; i < int(scene.lights.size()); ++i)
        if (std::holds_alternative<SpotLight>(scene.lights[std::size_t(i)].source)) return i;
    return -1;
}

SpotFalloff spotFalloff(const Scene& scene, int light, const ShadeResult* pin, int count) {
    SpotFalloff f;
    if (light < 0 || light >= int(scene.lights.size())) return f;
    const auto* spot = std::get_if<SpotLight>(&scene.lights[std::size_t(light)].source);
    if (!spot) return f;
    f.light = light;
    f.exponent = spot->exponent;
    f.cutoffDeg = spot->cutoffDeg;
    // Show the cone and a little beyond it, so that the step to 0 at Θ is seen.
    f.alphaMaxDeg = std::min(180.0, std::max(spot->cutoffDeg * 1.3, spot->cutoffDeg + 10.0));
    const Vec3 side = anyPerpendicular(spot->axis);
    count = std::max(2, count);
    for (int k = 0; k < count; ++k) {
        const double a = f.alphaMaxDeg * k / (count - 1);
        // A point one unit from the light at angle α to its axis: core's emission there is the spot factor.
        const Vec3 dir = spot->axis * std::cos(a * kDeg) + side * std::sin(a * kDeg);
        const auto in = incidentAt<double>(*spot, spot->position + dir);
        f.samples.push_back({a, in.emission});
    }
    if (pin && light < int(pin->lights.size())) {
        const auto& t = pin->lights[std::size_t(light)];
        f.pinAlphaDeg = std::acos(std::clamp(t.cosAlpha, -1.0, 1.0)) / kDeg;
        f.pinFactor = t.spot;
    }
    return f;
}

std::vector<TableMark> tableMarks(const GoniometricTable& table, double phiDeg) {
    std::vector<TableMark> marks;
    if (table.system != PhotometricSystem::TypeC) return marks;
    for (int side = 0; side < 2; ++side) {
        const double phi = std::fmod(phiDeg + 180.0 * side, 360.0);
        const bool onPlane = isTablePlane(table, phi);
        for (double theta : table.thetaDeg) {
            if (side == 1 && (theta <= 0 || theta >= 180)) continue;  // the axis directions lie on both sides
            marks.push_back({side == 0 ? theta : -theta, table.sample(theta, phi), onPlane});
        }
    }
    return marks;
}

}  // namespace lightlab::lab
