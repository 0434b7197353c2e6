// Each light type's limits (issue: "a spot with exponent 0 and cutoff 180° equals a point light", ...).
#include <catch2/catch.hpp>

#include <random>

#include "lightlab/lights/light.hpp"
#include "lightlab/shade_explained.hpp"
#include "test_helpers.hpp"

using namespace lightlab;
using namespace testing_helpers;

namespace {
std::vector<Vec3> somePoints() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<Vec3> points;
    for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng), u(rng));
    return points;
}
void requireSameColor(const Color& a, const Color& b, double relative) {
    for (int c = 0; c < 3; ++c) REQUIRE(a[c] == Approx(b[c]).epsilon(relative).margin(1e-12));
}
}  // namespace

TEST_CASE("a spot light with a 180° cutoff and exponent 0 is a point light", "[lights][spot]") {
    SpotLight spot;
    spot.position = {0.5, 2, 1};
    spot.axis = glm::normalize(Vec3(0.3, -1, 0.2));
    spot.cutoffDeg = 180;
    spot.exponent = 0;
    spot.intensity = {0.9, 0.6, 0.3};
    spot.attenuation = {1, 0.2, 0.1};
    PointLight point;
    point.position = spot.position;
    point.intensity = spot.intensity;
    point.attenuation = spot.attenuation;
    for (const Vec3& x : somePoints()) {
        const auto a = incidentAt(spot, x), b = incidentAt(point, x);
        requireSameColor(a.delivered, b.delivered, 1e-14);
        REQUIRE(a.skipped == SkipReason::None);
    }
}

TEST_CASE("a spot light delivers I0 cos^n α inside the cone and nothing outside", "[lights][spot]") {
    SpotLight spot;
    spot.position = {0, 0, 0};
    spot.axis = {0, 0, -1};
    spot.cutoffDeg = 30;
    spot.exponent = 10;
    spot.intensity = {1, 1, 1};
    // x straight below the light on the axis: α = 0
    CHECK(incidentAt(spot, Vec3(0, 0, -2)).delivered.r == Approx(1.0));
    // 20° off the axis
    const double a20 = 20 * M_PI / 180;
    const auto inside = incidentAt(spot, Vec3(std::sin(a20), 0, -std::cos(a20)) * 3.0);
    CHECK(inside.emission == Approx(std::pow(std::cos(a20), 10)));
    CHECK(inside.skipped == SkipReason::None);
    // 35° off the axis: outside the 30° cone
    const double a35 = 35 * M_PI / 180;
    const auto outside = incidentAt(spot, Vec3(std::sin(a35), 0, -std::cos(a35)));
    CHECK(outside.delivered.r == 0.0);
    CHECK(outside.skipped == SkipReason::OutsideSpotCone);
}

TEST_CASE("a goniometric light with a constant table is a point light", "[lights][goniometric]") {
    GoniometricLight gonio;
    gonio.position = {0.2, 1.5, -0.4};
    gonio.axis = {0, -1, 0};
    gonio.phiZero = {1, 0, 0};
    gonio.intensity = {0.7, 0.5, 0.2};
    gonio.attenuation = {1, 0, 0.3};
    gonio.table.thetaDeg = {0, 45, 90, 135, 180};
    gonio.table.phiDeg = {0, 90, 180, 270, 360};
    gonio.table.values.assign(25, 2.0);
    PointLight point;
    point.position = gonio.position;
    point.intensity = gonio.intensity * 2.0;
    point.attenuation = gonio.attenuation;
    for (auto interpolation :
         {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        gonio.table.interpolation = interpolation;
        for (const Vec3& x : somePoints())
            requireSameColor(incidentAt(gonio, x).delivered, incidentAt(point, x).delivered, 1e-12);
    }
}

TEST_CASE("a goniometric table is interpolated bilinearly between its entries and is 0 outside",
          "[lights][goniometric]") {
    GoniometricTable t;
    t.thetaDeg = {0, 30, 60};
    t.phiDeg = {0};
    t.values = {1.0, 0.5, 0.0};
    CHECK(t.sample(15, 123) == Approx(0.75));  // halfway between 1 and 0.5; one φ entry: symmetric
    CHECK(t.sample(45, 0) == Approx(0.25));
    CHECK(t.sample(60, 0) == Approx(0.0));
    CHECK(t.sample(75, 0) == 0.0);  // outside the θ range
    CHECK_FALSE(t.contains(75, 0));
    GoniometricTable two;
    two.thetaDeg = {0, 90};
    two.phiDeg = {0, 90};
    two.values = {0.0, 1.0,                    // φ = 0:  θ 0 → 0, θ 90 → 1
                  2.0, 3.0};                   // φ = 90: θ 0 → 2, θ 90 → 3
    CHECK(two.sample(45, 45) == Approx(1.5));  // mean of the four corners
    CHECK(two.sample(45, 0) == Approx(0.5));
    CHECK(two.sample(0, 45) == Approx(1.0));
    CHECK(two.sample(45, 120) == 0.0);  // φ beyond the table's (non-periodic) range
}

TEST_CASE("an area light shrunk to a tiny square approaches a point light of intensity L·A·cos θ'", "[lights][area]") {
    // A Lambertian emitter of radiance L and area A radiates I(θ') = L A cos θ' (θ' from its normal).
    // We compare what arrives at x with a point light of that intensity and inverse-square falloff.
    const Vec3 x(0.3, -1.0, 0.2);
    const Vec3 center(0, 1, 0);
    const Color L{2.0, 1.0, 0.5};
    double previousError = 1e9;
    for (double side : {0.5, 0.1, 0.01, 0.001}) {
        AreaLight area;
        area.center = center;
        area.edgeU = {side, 0, 0};
        area.edgeV = {0, 0, side};  // normal cross(u, v) = (0, −side², 0): facing down toward x
        area.radiance = L;
        area.samples = 16;
        Color sum;
        for (const auto& s : sampleIncidents(area, x)) sum += s.delivered;
        const Vec3 toX = x - center;
        const double d = length(toX);
        const double cosEmitter = dot(area.normal(), toX / d);
        const Color expected = L * (area.area() * cosEmitter / (d * d));
        const double error = std::abs(sum.r - expected.r) / expected.r;
        CHECK(error < previousError);
        previousError = error;
    }
    // The error shrinks at least linearly with the side (the jittered samples' centroid sits a fraction
    // of a stratum off the centre): about 1e-5 at side 0.001.
    CHECK(previousError < 5e-5);
}

TEST_CASE("a directional light delivers the same l and I everywhere", "[lights][directional]") {
    DirectionalLight sun;
    sun.direction = glm::normalize(Vec3(1, 2, 3));
    sun.intensity = {0.3, 0.4, 0.5};
    for (const Vec3& x : somePoints()) {
        const auto in = incidentAt(sun, x);
        REQUIRE(in.l == sun.direction);
        REQUIRE(in.delivered == sun.intensity);
    }
}

TEST_CASE("a light on the shaded point is skipped, not NaN", "[lights][degenerate]") {
    PointLight p;
    p.position = {1, 1, 1};
    const auto in = incidentAt(p, Vec3(1, 1, 1));
    CHECK(in.skipped == SkipReason::LightAtSurfacePoint);
    CHECK(isFinite(in.delivered));
}
