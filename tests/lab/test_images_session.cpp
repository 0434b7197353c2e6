// The progressive image (previews and band refinement must end in core's exact image), the
// difference and false-colour images, and opening scene files.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "app/state/scene_session.hpp"
#include "app/views/image_ops.hpp"
#include "app/views/progressive_image.hpp"
#include "lab_test_scenes.hpp"
#include "lightlab/render.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {
RenderRequest requestFor(const Scene& scene, int w, int h, std::uint64_t geometry, std::uint64_t lighting) {
    RenderRequest r;
    r.scene = &scene;
    r.width = w;
    r.height = h;
    r.geometryKey = geometry;
    r.lightingKey = lighting;
    return r;
}
std::vector<std::uint8_t> coreImage(const Scene& scene, int w, int h) {
    return renderImage(scene, traceHitBuffer(scene, w, h), Term::Total, preferredShadingImpl()).rgba8;
}
}  // namespace

TEST_CASE("a completed image is exactly core's render of the same size", "[lab][image]") {
    const Scene scene = lab_tests::sphereWithSun(LightingModel::BlinnPhong);
    ProgressiveImage image;
    image.complete(requestFor(scene, 40, 30, 1, 1));
    CHECK(image.refined());
    CHECK(image.rgba() == coreImage(scene, 40, 30));
}

TEST_CASE("a preview while interacting then refinement band by band ends in core's exact image", "[lab][image]") {
    Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    ProgressiveImage image;
    const auto req = requestFor(scene, 48, 40, 1, 1);
    CHECK(image.update(req, true, 0.001));  // a tiny budget forces a preview
    CHECK_FALSE(image.refined());
    CHECK(image.previewScale() >= 2);
    CHECK(image.width() == (48 + image.previewScale() - 1) / image.previewScale());  // shown small, scaled by the GPU
    CHECK(image.rgba().size() == std::size_t(image.width()) * std::size_t(image.height()) * 4);
    CHECK_FALSE(image.update(req, true, 0.001));  // still moving: keep the preview
    int calls = 0;
    while (!image.refined() && calls < 100) {
        image.update(req, false, 0.001);  // 4 rows per call at this budget
        ++calls;
    }
    CHECK(image.refined());
    CHECK(image.width() == 48);
    CHECK(calls >= 40 / 4);
    CHECK(image.rgba() == coreImage(scene, 48, 40));

    // The light changes, the geometry does not: the image follows (hits are reused).
    std::get<DirectionalLight>(scene.lights[0].source).intensity = {0.2, 0.9, 0.3};
    const auto lit = requestFor(scene, 48, 40, 1, 2);
    image.update(lit, false, 1e6);
    image.complete(lit);
    CHECK(image.rgba() == coreImage(scene, 48, 40));
}

TEST_CASE("the difference image is gain · |A − B| with its largest and mean value", "[lab][image]") {
    const std::vector<Color> a = {{1, 0.5, 0}, {0.2, 0.2, 0.2}};
    const std::vector<Color> b = {{0.5, 0.5, 0.25}, {0.2, 0.2, 0.2}};
    const DifferenceImage d = differenceImage(a, b, 2.0);
    CHECK(d.maxDifference == Approx(0.5));
    CHECK(d.meanDifference == Approx((0.5 + 0.25) / 6));
    REQUIRE(d.rgba.size() == 8);
    CHECK(int(d.rgba[0]) == 255);  // 2 · 0.5
    CHECK(int(d.rgba[1]) == 0);
    CHECK(int(d.rgba[2]) == 128);  // round(255 · 0.5)
    CHECK(int(d.rgba[4]) == 0);
    CHECK(differenceImage(a, {{0, 0, 0}}, 1).rgba.empty());
}

TEST_CASE("false colour shows which channels exceed 1", "[lab][image]") {
    std::uint8_t px[4];
    falseColourPixel({1.5, 0.5, 0.2}, true, px);
    CHECK((int(px[0]) == 255 && int(px[1]) == 0 && int(px[2]) == 0));
    falseColourPixel({1.2, 1.1, 0.9}, true, px);
    CHECK((int(px[0]) == 255 && int(px[1]) == 255 && int(px[2]) == 0));
    falseColourPixel({0.5, 0.5, 0.5}, true, px);
    CHECK((int(px[0]) == int(px[1]) && int(px[1]) == int(px[2]) && int(px[0]) == 64));  // dim gray: 0.5 · 0.5
    falseColourPixel({5, 5, 5}, false, px);
    CHECK((int(px[0]) == 0 && int(px[3]) == 255));
}

TEST_CASE("a scene file that fails to load keeps the current scene and names file and field", "[lab][session]") {
    LabState state;
    REQUIRE(openSceneFile(state, std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/03-phong-table.json", "phong-table"));
    const std::string title = state.scene.title.en;
    const std::size_t lights = state.scene.lights.size();
    const std::string bad = std::string(LIGHTLAB_TEST_TMP) + "/lab_unit_broken.json";
    {
        std::ofstream out(bad);
        out << R"({"lights": [{"type": "spot", "name": "s", "position": [0,0,1], "axis": [0,0,-1], "cutoff_deg": 200,
                   "intensity": [1,1,1]}], "objects": []})";
    }
    CHECK_FALSE(openSceneFile(state, bad));
    CHECK(state.error.find(bad) != std::string::npos);
    CHECK(state.error.find("cutoff_deg") != std::string::npos);
    CHECK(state.scene.title.en == title);
    CHECK(state.scene.lights.size() == lights);
    CHECK_FALSE(openSceneFile(state, "/nonexistent/scene.json"));
    CHECK(state.scene.title.en == title);
    std::remove(bad.c_str());
}

TEST_CASE("variants switch the shown scene and pins are traced again and pins outside the image are refused",
          "[lab][session]") {
    LabState state;
    REQUIRE(openSceneFile(state, std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/03-phong-table.json", "phong-table"));
    REQUIRE(state.loaded.variants.size() == 3);
    CHECK(pinPixel(state, state.scene.width / 2, state.scene.height / 2, false));
    CHECK_FALSE(pinPixel(state, state.scene.width, 0, false));
    CHECK(state.pins.size() == 1);
    selectVariant(state, 2);  // phi-0: the light straight along the view
    const Vec3 l = std::get<DirectionalLight>(state.scene.lights[0].source).direction;
    CHECK(l.z == Approx(1));
    CHECK(state.scene.variants.size() == 3);  // still comparable
    CHECK(state.pins[0].hit.hit());
    selectVariant(state, -1);
    CHECK(std::get<DirectionalLight>(state.scene.lights[0].source).direction.z == Approx(0.5).margin(1e-6));
}
