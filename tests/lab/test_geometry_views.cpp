// View geometry of the lab: the cross-section's plane, curve and lobe; camera moves; light dragging.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numbers>

#include "app/views/cross_section.hpp"
#include "app/views/view_camera.hpp"
#include "lab_test_scenes.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {
const double kSin60 = std::sin(60 * std::numbers::pi / 180);
SurfacePointT<double> frontPoint(const Scene& s) { return {{0, 0, 1}, {0, 0, 1}, s.objects[0].material}; }
}  // namespace

TEST_CASE("in the plane of n and l the light direction has components sin φ and cos φ and nothing out of the plane",
          "[lab][cross]") {
    const PlaneFrame f = makePlaneFrame({0, 0, 1}, {0, 0, 1}, {kSin60, 0, 0.5});
    CHECK(glm::dot(f.u, f.n) == Approx(0).margin(1e-12));
    CHECK(glm::length(f.b) == Approx(1));
    const glm::dvec2 l = toPlane(f, {kSin60, 0, 0.5});
    CHECK(l.x == Approx(kSin60));
    CHECK(l.y == Approx(0.5));
    CHECK(outOfPlane(f, {kSin60, 0, 0.5}) == Approx(0).margin(1e-12));
    // A direction leaving the plane keeps its out-of-plane part through fromPlane.
    const Vec3 d = glm::normalize(Vec3(0.3, 0.4, 0.8));
    const Vec3 back = fromPlane(f, toPlane(f, d), outOfPlane(f, d));
    CHECK(glm::length(back - d) == Approx(0).margin(1e-9));
    // n ∥ along: any tangent, still a frame.
    const PlaneFrame g = makePlaneFrame({0, 0, 0}, {0, 0, 1}, {0, 0, 1});
    CHECK(glm::dot(g.u, g.n) == Approx(0).margin(1e-12));
}

TEST_CASE("the cut of a unit sphere through a surface point is a unit circle below it", "[lab][cross]") {
    const PlaneFrame f = makePlaneFrame({0, 0, 1}, {0, 0, 1}, {1, 0, 0});
    const auto runs = surfaceCurve(Sphere{{0, 0, 0}, 1}, f, 10);
    REQUIRE(runs.size() == 1);
    for (const auto& p : runs[0]) CHECK(glm::length(p - glm::dvec2(0, -1)) == Approx(1).margin(1e-9));
    // A floor plane through the point is the u axis.
    const auto floor = surfaceCurve(Plane{{0, 0, 1}, {0, 0, 1}, 0}, f, 2);
    REQUIRE(floor.size() == 1);
    for (const auto& p : floor[0]) CHECK(p.y == Approx(0).margin(1e-12));
}

TEST_CASE("Lambert's lobe is a circle of radius r_d · I · cos φ and Phong's peaks at r with r_s · I",
          "[lab][cross][lobe]") {
    Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const PlaneFrame f = makePlaneFrame({0, 0, 1}, {0, 0, 1}, {kSin60, 0, 0.5});
    const auto lobe = sampleLobe(scene, frontPoint(scene), f, 0, 181);
    REQUIRE(lobe.size() == 181);
    for (const auto& s : lobe) CHECK(s.diffuse == Approx(0.8 * 0.5));  // gray, so luminance = the channel
    const auto peak =
        std::max_element(lobe.begin(), lobe.end(), [](auto& a, auto& b) { return a.specular < b.specular; });
    // r = 2(n·l)n − l = (−sin 60°, 0, cos 60°): 60° from n on the side away from l.
    CHECK(peak->angleDeg == Approx(-60).margin(1.0));
    CHECK(peak->specular == Approx(0.5).epsilon(1e-3));
    // Grazing directions see almost nothing of the highlight (cos^10 of 30° and more off r).
    CHECK(lobe.back().specular < 0.5 * std::pow(std::cos(60 * std::numbers::pi / 180), 10) * 1.01);

    scene.model = LightingModel::Lambert;
    for (const auto& s : sampleLobe(scene, frontPoint(scene), f, -1, 31)) CHECK(s.specular == 0);
}

TEST_CASE("orbiting keeps the distance to the target and never flips over the pole", "[lab][camera]") {
    Camera c;
    c.position = {0, 0, 8};
    c.target = {0, 0, 0};
    orbitCamera(c, 30, 20);
    CHECK(glm::length(c.position - c.target) == Approx(8));
    CHECK(c.position.y > 0);  // pitched up
    for (int i = 0; i < 20; ++i) orbitCamera(c, 0, 30);
    const double elevation = std::asin(c.position.y / 8) * 180 / std::numbers::pi;
    CHECK(elevation == Approx(88).margin(0.01));
    zoomCamera(c, 0.5);
    CHECK(glm::length(c.position - c.target) == Approx(4));
    zoomCamera(c, 1e-9);
    CHECK(glm::length(c.position - c.target) == Approx(0.05));
}

TEST_CASE("dragging a point light puts it under the mouse at the same depth", "[lab][camera][drag]") {
    Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    Light bulb;
    bulb.name = "bulb";
    bulb.source = PointLight{{1, 1, 1}, {1, 1, 1}, {}};
    scene.lights.push_back(bulb);
    const double depthBefore = glm::dot(Vec3(1, 1, 1) - scene.camera.position, scene.camera.forward());
    dragLightToPixel(scene, 1, 10.5, 20.5, 64, 64);
    const Vec3 p = std::get<PointLight>(scene.lights[1].source).position;
    double px = 0, py = 0;
    REQUIRE(scene.camera.projectToPixel(p, 64, 64, px, py));
    CHECK(px == Approx(10.5));
    CHECK(py == Approx(20.5));
    CHECK(glm::dot(p - scene.camera.position, scene.camera.forward()) == Approx(depthBefore));

    // A directional light turns; its direction stays unit.
    const Vec3 before = std::get<DirectionalLight>(scene.lights[0].source).direction;
    dragLightToPixel(scene, 0, 5, 5, 64, 64);
    const Vec3 after = std::get<DirectionalLight>(scene.lights[0].source).direction;
    CHECK(glm::length(after) == Approx(1));
    CHECK(glm::length(after - before) > 0.1);
}
