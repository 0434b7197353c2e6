// Scenes that are not closed, and determinism over threads (E39).
#include <catch2/catch.hpp>

#include "../unit/test_helpers.hpp"
#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/global/progressive_render.hpp"
#include "lightlab/render.hpp"

using namespace lightlab;

namespace {
Scene floorOnly() {
    Scene scene;
    scene.width = scene.height = 24;
    scene.camera.position = {0, 3, 6};
    scene.camera.target = {0, 0, 0};
    scene.objects.push_back({"floor", Plane{{0, 0, 0}, {0, 1, 0}, 0}, Material{}});
    scene.lights.push_back(testing_helpers::pointLight("bulb", {1, 2, 1}, {1, 1, 1}));
    return scene;
}
Scene ballOnFloor() {
    Scene scene = floorOnly();
    Material red;
    red.diffuse = {0.8, 0.1, 0.1};
    scene.objects.push_back({"ball", Sphere{{0, 0.7, 0}, 0.7}, red});
    scene.lights.push_back(testing_helpers::directionalLight("sun", {-1, 2, 0.5}, {0.5, 0.5, 0.5}));
    AreaLight panel;
    panel.center = {0, 3, 0};
    panel.edgeU = {1, 0, 0};
    panel.edgeV = {0, 0, 1};
    scene.lights.push_back({"panel", panel, true, {}});
    return scene;
}
}  // namespace

TEST_CASE("open scene: a single plane has no light from other surfaces, and its direct light is local") {
    Scene scene = floorOnly();
    global::GlobalSettings settings;
    settings.bounces = global::kUnlimitedBounces;
    settings.ambient = false;
    settings.samples = 4;
    global::ProgressiveRender render(scene, settings);
    render.addPasses(3);
    const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
    const RenderedImage local = renderImage(scene, hits, Term::Total);
    // Every bounce off an infinite plane leaves into the empty half-space: nothing comes back, and
    // the mean of 12 equal paths is the local value (up to the rounding of their sum).
    for (std::size_t i = 0; i < local.linear.size(); ++i)
        for (int c = 0; c < 3; ++c) REQUIRE(render.mean()[i][c] == Approx(local.linear[i][c]).epsilon(1e-14));
    const global::GlobalPixel p = global::estimatePixel(scene, settings, 12, 20, 50);
    REQUIRE(p.hit);
    REQUIRE(isBlack(p.indirect));
    REQUIRE(isBlack(p.indirectStdError));
    REQUIRE(p.visibility == std::vector<double>{1.0});
}

TEST_CASE("open scene: a scene with no objects renders its background") {
    Scene scene;
    scene.width = scene.height = 4;
    scene.background = {0.1, 0.2, 0.3};
    global::GlobalSettings settings;
    settings.bounces = 2;
    global::ProgressiveRender render(scene, settings);
    render.addPasses(2);
    for (const Color& c : render.mean()) REQUIRE(c == scene.background);
    REQUIRE_FALSE(global::estimatePixel(scene, settings, 0, 0, 3).hit);
}

TEST_CASE("determinism: 1 and 2 threads give the same image and standard errors, bit for bit") {
    const Scene scene = ballOnFloor();
    global::GlobalSettings settings;
    settings.bounces = global::kUnlimitedBounces;
    settings.rouletteAfter = 1;
    settings.samples = 2;
    settings.seed = 42;
    global::ProgressiveRender one(scene, settings), two(scene, settings);
    one.setThreadCount(1);
    two.setThreadCount(2);
    one.addPasses(3);
    two.addPasses(1);
    two.addPasses(2);  // passes added in steps draw the same seeds as at once
    REQUIRE(one.mean() == two.mean());
    REQUIRE(one.standardError() == two.standardError());
    // A different seed gives a different image: the seed is used.
    settings.seed = 43;
    global::ProgressiveRender other(scene, settings);
    other.addPasses(3);
    REQUIRE(other.mean() != one.mean());
}

TEST_CASE("determinism: a pixel's estimate sums the paths of the render's passes") {
    const Scene scene = ballOnFloor();
    global::GlobalSettings settings;
    settings.bounces = 2;
    settings.samples = 3;
    settings.seed = 5;
    global::ProgressiveRender render(scene, settings);
    render.addPasses(4);
    const int x = 12, y = 14;
    const global::GlobalPixel p = global::estimatePixel(scene, settings, x, y, 12);
    REQUIRE(p.hit);
    const Color& m = render.mean()[std::size_t(y) * std::size_t(scene.width) + std::size_t(x)];
    REQUIRE(p.total.r == Approx(m.r).epsilon(1e-12));
    REQUIRE(p.total.g == Approx(m.g).epsilon(1e-12));
    REQUIRE(p.total.b == Approx(m.b).epsilon(1e-12));
}

TEST_CASE("colour bleeding: light from a red ball makes the white floor beside it redder") {
    Scene scene = ballOnFloor();
    global::GlobalSettings settings;
    settings.bounces = 1;
    settings.ambient = false;
    double px = 0, py = 0;  // the floor just beside the ball, which fills much of its sky
    REQUIRE(scene.camera.projectToPixel({0.8, 0, 0.2}, scene.width, scene.height, px, py));
    const global::GlobalPixel p = global::estimatePixel(scene, settings, int(px), int(py), 2000);
    REQUIRE(p.hit);
    // The floor's r_d is grey; what it gets back from the ball has the ball's r_d (0.8, 0.1, 0.1).
    REQUIRE(p.indirect.r > p.indirect.g + 3 * (p.indirectStdError.r + p.indirectStdError.g));
}
