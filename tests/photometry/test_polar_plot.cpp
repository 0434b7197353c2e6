// The lab's data for a goniometric light's pictures: the polar section and the photometric solid.
#include <cmath>
#include <numbers>

#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "lightlab/photometry/polar_plot.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kRadians = std::numbers::pi / 180;

TEST_CASE("the polar section shows the phi half-plane on the right and phi + 180 on the left", "[polar]") {
    GoniometricTable t;  // I = 100 + θ in the half-plane φ = 0…180, 10 elsewhere (a made-up asymmetry)
    t.thetaDeg = {0, 90, 180};
    t.phiDeg = {0, 90, 180, 270, 360};
    t.values = {100, 190, 280, 100, 190, 280, 100, 190, 280, 10, 10, 10, 100, 190, 280};
    const PolarSection s = polarSection(t, 90, 360);
    REQUIRE(s.points.size() == 361);
    CHECK(s.points.front().angleDeg == -180);
    CHECK(s.points.back().angleDeg == 180);
    CHECK(s.points[180].angleDeg == 0);
    CHECK(s.points[180 + 45].intensity == Approx(t.sample(45, 90)));   // right: φ = 90°
    CHECK(s.points[180 - 45].intensity == Approx(t.sample(45, 270)));  // left: φ = 270°
    CHECK(s.points[180 - 45].intensity == Approx(10));
    CHECK(s.maxIntensity == Approx(280));
    // Data-sheet layout: the axis points down the page.
    const PolarPoint down{0, 50};
    CHECK(down.x() == Approx(0).margin(1e-12));
    CHECK(down.y() == Approx(-50));
    const PolarPoint side{90, 20};
    CHECK(side.x() == Approx(20));
}

TEST_CASE("the photometric solid has one vertex per grid direction at I times the direction", "[polar]") {
    const GoniometricTable t = goniometricTableFromIes(loadIes(lightlab::test::iesPath("hew_t5ho_cable_overhead.ies")));
    const DistributionMesh m = distributionMesh(t, 18, 36);
    REQUIRE(m.points.size() == std::size_t(19 * 37));
    for (int i = 0; i <= 18; i += 3)
        for (int j = 0; j <= 36; j += 5) {
            const int k = m.index(i, j);
            const double theta = 10.0 * i, phi = 10.0 * j;
            CHECK(glm::length(m.directions[std::size_t(k)]) == Approx(1));
            CHECK(m.directions[std::size_t(k)].z == Approx(std::cos(theta * kRadians)).margin(1e-12));
            CHECK(m.intensity[std::size_t(k)] == Approx(t.sample(theta, std::min(phi, 360.0))));
            CHECK(glm::length(m.points[std::size_t(k)]) == Approx(m.intensity[std::size_t(k)]).margin(1e-9));
        }
    CHECK(m.maxIntensity == Approx(t.maxValue()).epsilon(0.01));
}

TEST_CASE("the light frame maps to the world: x to phi_zero, y to axis x phi_zero, z to the axis", "[polar]") {
    GoniometricLight g;
    g.axis = {0, -1, 0};
    g.phiZero = {0, 0, 1};
    const Vec3 z = lightFrameToWorld(g, {0, 0, 1}), x = lightFrameToWorld(g, {1, 0, 0}),
               y = lightFrameToWorld(g, {0, 1, 0});
    CHECK(z == g.axis);
    CHECK(x == g.phiZero);
    CHECK(y == glm::cross(g.axis, g.phiZero));
}
