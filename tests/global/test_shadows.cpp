// Shadows (E35, E36) against analytic cases.
#include <catch2/catch.hpp>

#include <cmath>

#include "../unit/test_helpers.hpp"
#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/global/progressive_render.hpp"
#include "lightlab/global/visibility.hpp"

using namespace lightlab;

namespace {
/// A floor y = 0 and a sphere of radius R at height h above it.
Scene sphereOverFloor(double R, double h) {
    Scene scene;
    scene.objects.push_back({"floor", Plane{{0, 0, 0}, {0, 1, 0}, 0}, Material{}});
    scene.objects.push_back({"ball", Sphere{{0, h, 0}, R}, Material{}});
    return scene;
}
}  // namespace

TEST_CASE("shadows: a sphere's shadow on a plane under a directional light is the analytic ellipse") {
    // Light from l = (sin a, cos a, 0) (toward the light). A floor point p is in shadow when the ray
    // p + t l meets the sphere, i.e. when p lies in the cylinder of radius R about the line through the
    // centre c along l. That cylinder cuts y = 0 in an ellipse centred at c − (h / l_y) l with semi-axes
    // R / l_y along x and R along z.
    const double R = 0.5, h = 1.2;
    for (double a : {0.0, 0.5, 1.0}) {
        Scene scene = sphereOverFloor(R, h);
        const Vec3 l(std::sin(a), std::cos(a), 0);
        scene.lights.push_back(testing_helpers::directionalLight("sun", l, {1, 1, 1}));
        const double cx = -h * l.x / l.y;
        int inside = 0, outside = 0;
        SampleSequence random(1);
        for (int i = -60; i <= 60; ++i)
            for (int k = -60; k <= 60; ++k) {
                const double x = cx + i * 0.02, z = k * 0.02;
                const double dx = (x - cx) * l.y / R, dz = z / R;
                const double ellipse = dx * dx + dz * dz;    // < 1 inside the shadow
                if (std::abs(ellipse - 1) < 0.02) continue;  // the boundary itself: rounding decides
                const double v = global::lightVisibility(scene, 0, {x, 0, z}, {0, 1, 0}, 16, random);
                INFO("a = " << a << ", point (" << x << ", 0, " << z << "), ellipse " << ellipse);
                REQUIRE(v == (ellipse < 1 ? 0.0 : 1.0));
                (ellipse < 1 ? inside : outside)++;
            }
        REQUIRE(inside > 100);
        REQUIRE(outside > 100);
    }
}

TEST_CASE("shadows: a point light is blocked only by objects between it and the point") {
    Scene scene = sphereOverFloor(0.5, 1);
    scene.lights.push_back(testing_helpers::pointLight("bulb", {0, 3, 0}, {1, 1, 1}));
    SampleSequence random(1);
    REQUIRE(global::lightVisibility(scene, 0, {0, 0, 0}, {0, 1, 0}, 16, random) == 0.0);
    REQUIRE(global::lightVisibility(scene, 0, {3, 0, 0}, {0, 1, 0}, 16, random) == 1.0);
    // The light between the ball and the floor: the ball behind the light does not shade the floor.
    scene.lights[0] = testing_helpers::pointLight("bulb", {0, 0.3, 0}, {1, 1, 1});
    REQUIRE(global::lightVisibility(scene, 0, {0, 0, 0}, {0, 1, 0}, 16, random) == 1.0);
}

TEST_CASE("shadows: an area light half hidden by an edge is seen by exactly half of its even strata") {
    // A 2 × 2 light at height 2 above the origin, facing down; a slab covers x < 0 at height 1. The ray
    // from the origin to the light's point (u, 2, v) crosses the slab at x ≈ u / 2: blocked iff u < 0,
    // so for k × k strata with k even exactly half of them are hidden, whatever the jitter.
    Scene scene;
    scene.objects.push_back({"floor", Plane{{0, 0, 0}, {0, 1, 0}, 0}, Material{}});
    scene.objects.push_back({"slab", Box{{-5, 1, 0}, {10, 0.1, 10}}, Material{}});
    AreaLight area;
    area.center = {0, 2, 0};
    area.edgeU = {2, 0, 0};
    area.edgeV = {0, 0, 2};  // front = cross(edgeU, edgeV) = (0, -4, 0): facing down
    scene.lights.push_back({"panel", area, true, {}});
    SampleSequence random(7);
    for (int samples : {4, 16, 64})
        REQUIRE(global::lightVisibility(scene, 0, {0, 0, 0}, {0, 1, 0}, samples, random) == 0.5);
    // Far to the right nothing is hidden, far under the slab everything is.
    REQUIRE(global::lightVisibility(scene, 0, {3, 0, 0}, {0, 1, 0}, 16, random) == 1.0);
    REQUIRE(global::lightVisibility(scene, 0, {-3, 0, 0}, {0, 1, 0}, 16, random) == 0.0);
}

TEST_CASE("shadows: a pixel in the shadow keeps the local terms but gets none of them") {
    Scene scene = sphereOverFloor(0.5, 1.2);
    scene.lights.push_back(testing_helpers::directionalLight("sun", {1, 1, 0}, {1, 1, 1}));
    scene.camera.position = {0, 8, 0};
    scene.camera.target = {0, 0, 0};
    scene.camera.up = {0, 0, -1};
    scene.camera.projection = Projection::Orthographic;
    scene.camera.orthoHeight = 4;
    scene.width = scene.height = 64;
    global::GlobalSettings settings;
    settings.ambient = false;
    auto pixelOf = [&](const Point3& p, int& x, int& y) {
        double px = 0, py = 0;
        REQUIRE(scene.camera.projectToPixel(p, scene.width, scene.height, px, py));
        x = int(px), y = int(py);
    };
    int x = 0, y = 0;
    pixelOf({-1.2, 0, 0}, x, y);  // the shadow's centre c − (h / l_y) l (l = (1, 1, 0) / √2)
    const global::GlobalPixel shaded = global::estimatePixel(scene, settings, x, y, 1);
    REQUIRE(shaded.visibility[0] == 0.0);
    REQUIRE(shaded.direct.r > 0.1);
    REQUIRE(isBlack(shaded.directShadowed));
    REQUIRE(isBlack(shaded.total));
    pixelOf({1.5, 0, 1.5}, x, y);
    const global::GlobalPixel lit = global::estimatePixel(scene, settings, x, y, 1);
    REQUIRE(lit.visibility[0] == 1.0);
    REQUIRE(lit.directShadowed == lit.direct);
    REQUIRE(lit.total == lit.direct);
}
