// The lab's progressive image beyond the local model (app/views/global_image.hpp) and the
// step-through's additions (app/views/global_steps.hpp), without a display.
#include <catch2/catch.hpp>

#include <cmath>

#include "app/views/global_image.hpp"
#include "app/views/global_steps.hpp"
#include "app/views/inspection.hpp"
#include "lab_test_scenes.hpp"
#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/scene_io.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {
/// A ball on a floor under a directional light straight from above: the floor point below the
/// ball's centre is in its shadow (the vertical through it meets the ball), a floor point 3 units
/// to the side is lit.
Scene ballOnFloor() {
    Scene s = lab_tests::sphereWithSun(LightingModel::Lambert);
    s.width = 48;
    s.height = 36;
    s.camera.position = {0, 6, 6};
    s.camera.target = {0, -1, 0};
    s.camera.fovDeg = 60;
    s.lights[0].source = DirectionalLight{{0, 1, 0}, {1, 1, 1}};
    SceneObject floor;
    floor.name = "floor";
    floor.shape = Plane{{0, -1, 0}, {0, 1, 0}, 0};
    floor.material.diffuse = {0.5, 0.5, 0.5};
    s.objects.push_back(floor);
    return s;
}

GlobalRequest requestFor(const Scene& scene, int target) {
    GlobalRequest r;
    r.scene = &scene;
    r.settings = labGlobalSettings(scene);
    r.width = scene.width;
    r.height = scene.height;
    r.key = 7;
    r.targetPasses = target;
    return r;
}
}  // namespace

TEST_CASE("global image: a scene without a global object gets shadows and all bounces, without ambient",
          "[lab][global]") {
    const Scene scene = ballOnFloor();
    REQUIRE_FALSE(scene.global);
    const global::GlobalSettings s = labGlobalSettings(scene);
    CHECK(s.shadows);
    CHECK(s.bounces == -1);
    CHECK_FALSE(s.ambient);
    Scene withOwn = scene;
    global::GlobalSettings own;
    own.bounces = 2;
    own.shadows = false;
    withOwn.global = own;
    CHECK(labGlobalSettings(withOwn).bounces == 2);
    CHECK_FALSE(labGlobalSettings(withOwn).shadows);
}

TEST_CASE("global image: while the scene changes one pass at reduced resolution, when still full resolution",
          "[lab][global]") {
    const Scene scene = ballOnFloor();
    GlobalRequest req = requestFor(scene, 4);
    GlobalImage image;
    // A budget no pass can meet: the coarsest preview, one pass.
    REQUIRE(image.update(req, true, 1e-6, false));
    CHECK(image.passes() == 1);
    CHECK(image.scale() > 1);
    CHECK(image.width() == scene.width / image.scale());
    CHECK(image.rgba().size() == std::size_t(4 * image.width() * image.height()));
    // The next change while dragging starts again (one pass, not accumulated over moves).
    req.key = 8;
    REQUIRE(image.update(req, true, 1e-6, false));
    CHECK(image.passes() == 1);
    CHECK(image.scale() > 1);
    // Still: full resolution, passes added frame by frame up to the target, then nothing more.
    int frames = 0;
    while (!image.finished() && frames < 100) {
        image.update(req, false, 1e-6, false);
        ++frames;
        CHECK(image.scale() == 1);
    }
    CHECK(image.finished());
    CHECK(frames == 4);  // at least one pass per frame, and the budget allows no second
    CHECK(image.passes() == 4);
    CHECK(image.width() == scene.width);
    CHECK(image.linear().size() == std::size_t(scene.width * scene.height));
    CHECK_FALSE(image.update(req, false, 1000, false));
    CHECK(image.passes() == 4);
}

TEST_CASE("global image: passes added over many frames give the image of all passes at once", "[lab][global]") {
    const Scene scene = ballOnFloor();
    const GlobalRequest req = requestFor(scene, 6);
    GlobalImage framewise, atOnce;
    while (!framewise.finished()) framewise.update(req, false, 1e-6, false);
    atOnce.update(req, false, 0, true);
    REQUIRE(atOnce.passes() == 6);
    REQUIRE(framewise.passes() == 6);
    CHECK(framewise.linear() == atOnce.linear());
    CHECK(framewise.rgba() == atOnce.rgba());
    CHECK(atOnce.meanStandardError() > 0);
}

TEST_CASE("global steps: visibility per light, indirect light against the ambient term, the sum", "[lab][global]") {
    const Scene scene = ballOnFloor();
    // The floor point straight below the ball's centre, (0, -1, 0): the light from above is blocked.
    const PixelHit hit{{0, -1, 0}, {0, 1, 0}, 1};
    const Pin pin{0, 0, hit};
    const auto local = inspectPin(scene, pin);
    REQUIRE(local);
    global::GlobalPixel g;
    g.hit = true;
    g.visibility = {0.0};
    g.direct = local->total - local->ambient;
    g.indirect = {0.05, 0.05, 0.05};
    g.indirectStdError = {0.01, 0.01, 0.01};
    g.ambient = local->ambient;
    g.total = g.indirect;
    g.samples = 64;
    const auto steps = globalSteps(scene, *local, g, labGlobalSettings(scene), Translator(Lang::En));
    REQUIRE(steps.size() == 3);
    CHECK(steps[0].id == "visibility");
    CHECK(steps[0].light == 0);
    CHECK(steps[0].sentence.find("V = 0.000") != std::string::npos);
    CHECK(steps[0].sentence.find("shadow") != std::string::npos);
    CHECK(steps[1].id == "indirect");
    CHECK(steps[1].sentence.find(rgbText(g.indirect) + " ± " + rgbText(g.indirectStdError)) != std::string::npos);
    CHECK(steps[1].sentence.find("64 paths") != std::string::npos);
    CHECK(steps[1].sentence.find(rgbText(local->ambient)) != std::string::npos);
    CHECK(steps[2].id == "global_sum");
    const auto de = globalSteps(scene, *local, g, labGlobalSettings(scene), Translator(Lang::De));
    CHECK(de[0].sentence.find("Schatten") != std::string::npos);
    CHECK(de[1].sentence.find("64 Pfaden") != std::string::npos);
}
