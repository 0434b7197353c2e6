// Scene files: every bad input gets one clear message naming the file, the field path and the
// value; good files round-trip.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

using namespace lightlab;
using Catch::Matchers::Contains;

namespace {

const char* kGood = R"({
  "camera": {"position": [0, 0, 8], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "image": {"width": 64, "height": 48},
  "model": "phong", "display": "preserve-hue", "ambient": [0.1, 0.1, 0.1],
  "lights": [
    {"type": "directional", "name": "sun", "direction": [0, 0, 2], "intensity": [1, 1, 1]},
    {"type": "point", "name": "bulb", "position": [1, 2, 3], "intensity": [0.5, 0.4, 0.3], "attenuation": [1, 0.2, 0.1]},
    {"type": "spot", "name": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff_deg": 30, "exponent": 8,
     "intensity": [1, 1, 1]}
  ],
  "objects": [{"name": "ball", "shape": "sphere", "center": [0, 0, 0], "radius": 1,
               "material": {"diffuse": [0.7, 0.5, 0.4], "specular": [0.5, 0.5, 0.5], "shininess": 32}}]
})";

/// kGood with one substring replaced: the way each bad case is made.
std::string withReplaced(const std::string& from, const std::string& to) {
    std::string s = kGood;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
    return s;
}

std::string errorOf(const std::string& text) {
    try {
        parseScene(text, "bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no error for a bad scene");
    return "";
}

}  // namespace

TEST_CASE("a good scene parses with every field", "[scene]") {
    const Scene s = parseScene(kGood, "good.json");
    CHECK(s.model == LightingModel::Phong);
    CHECK(s.display == DisplayMode::PreserveHue);
    CHECK(s.width == 64);
    REQUIRE(s.lights.size() == 3);
    CHECK(std::get<DirectionalLight>(s.lights[0].source).direction == Vec3(0, 0, 1));  // normalised
    CHECK(std::get<PointLight>(s.lights[1].source).attenuation.quadratic == 0.1);
    CHECK(std::get<SpotLight>(s.lights[2].source).cutoffDeg == 30);
    CHECK(s.objects[0].material.shininess == 32);
}

TEST_CASE("a scene survives writing and reading back", "[scene]") {
    const Scene a = parseScene(kGood, "good.json");
    const Scene b = parseScene(sceneToJson(a), "again.json");
    CHECK(sceneToJson(a) == sceneToJson(b));
    CHECK(b.lights.size() == a.lights.size());
}

TEST_CASE("bad scenes: one clear message naming file, field and value", "[scene][errors]") {
    struct Case {
        std::string text, mustContain1, mustContain2;
    };
    const std::vector<Case> cases = {
        {withReplaced("\"model\": \"phong\",", "\"model\": \"phong\""), "line 4", "column"},  // syntax: missing comma
        {withReplaced("\"cutoff_deg\": 30", "\"cutoff_deg\": 200"), "lights[2].cutoff_deg", "200"},
        {withReplaced("\"cutoff_deg\": 30", "\"cutoff_deg\": 0"), "lights[2].cutoff_deg", "(0, 180]"},
        {withReplaced("\"cutoff_deg\": 30", "\"cutof_deg\": 30"), "lights[2].cutof_deg", "unknown field"},  // a typo
        {withReplaced("\"exponent\": 8", "\"exponent\": -1"), "lights[2].exponent", "-1"},
        {withReplaced("\"shininess\": 32", "\"shininess\": -2"), "objects[0].material.shininess", "-2"},
        {withReplaced("\"shininess\": 32", "\"shininess\": \"high\""), "objects[0].material.shininess",
         "expected a number"},
        {withReplaced("\"direction\": [0, 0, 2]", "\"direction\": [0, 0, 0]"), "lights[0].direction", "no direction"},
        {withReplaced("\"axis\": [0, -1, 0]", "\"axis\": [0, 0]"), "lights[2].axis", "3 numbers"},
        {withReplaced("\"intensity\": [0.5, 0.4, 0.3]", "\"intensity\": [0.5, -0.4, 0.3]"), "lights[1].intensity",
         "negative"},
        {withReplaced("\"intensity\": [0.5, 0.4, 0.3]", "\"intensity\": [0.5, 1e999, 0.3]"), "1e999", "finite"},
        {withReplaced("\"radius\": 1", "\"radius\": NaN"), "bad.json", "syntax error"},  // NaN is not JSON
        {withReplaced("\"radius\": 1", "\"radius\": 0"), "objects[0].radius", "0"},
        {withReplaced("\"type\": \"spot\"", "\"type\": \"spto\""), "lights[2].type", "\"spto\""},
        {withReplaced("\"model\": \"phong\"", "\"model\": \"gouraud\""), "model", "\"gouraud\""},
        {withReplaced("\"display\": \"preserve-hue\"", "\"display\": \"tonemap\""), "display", "clamp"},
        {withReplaced("\"attenuation\": [1, 0.2, 0.1]", "\"attenuation\": [0, 0, 0]"), "lights[1].attenuation",
         "divide by zero"},
        {withReplaced("\"attenuation\": [1, 0.2, 0.1]", "\"attenuation\": [1, -0.2, 0.1]"), "lights[1].attenuation",
         "negative"},
        {withReplaced("\"width\": 64", "\"width\": 0"), "image.width", "0"},
        {withReplaced("\"width\": 64", "\"width\": 6.5"), "image.width", "whole number"},
        {withReplaced("\"fov_deg\": 30", "\"fov_deg\": 30, \"zoom\": 2"), "camera.zoom", "unknown field"},
        {withReplaced("\"lights\": [", "\"lights\": {\"a\": 1}, \"x\": ["), "lights", "expected an array"},
        {withReplaced("\"target\": [0, 0, 0]", "\"target\": [0, 0, 8]"), "camera.target", "camera position"},
        {"[1, 2, 3]", "bad.json", "expected an object"},
        {"", "bad.json", "not valid JSON"},
    };
    for (const auto& c : cases) {
        const std::string message = errorOf(c.text);
        INFO(message);
        CHECK_THAT(message, Contains("bad.json"));
        CHECK_THAT(message, Contains(c.mustContain1));
        CHECK_THAT(message, Contains(c.mustContain2));
    }
}

TEST_CASE("a missing scene file is an error naming it", "[scene][errors]") {
    try {
        loadScene("/nonexistent/folder/scene.json");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()), Contains("/nonexistent/folder/scene.json"));
        CHECK_THAT(std::string(e.what()), Contains("no such file"));
    }
}

TEST_CASE("variants are whole scenes made by a merge patch", "[scene][variants]") {
    const std::string text = withReplaced(
        "\"model\": \"phong\",",
        "\"model\": \"phong\", \"variants\": [{\"name\": \"blinn\", \"patch\": {\"model\": \"blinn-phong\"}}],");
    const Scene s = parseScene(text, "v.json");
    REQUIRE(s.variants.size() == 1);
    CHECK(s.variants[0].scene->model == LightingModel::BlinnPhong);
    CHECK(s.variants[0].scene->lights.size() == 3);
    const std::string bad =
        withReplaced("\"model\": \"phong\",",
                     "\"model\": \"phong\", \"variants\": [{\"name\": \"x\", \"patch\": {\"ambient\": [1, 1]}}],");
    CHECK_THAT(errorOf(bad), Contains("variants[0].patch.ambient"));
}

TEST_CASE("every preset in scenes/ loads", "[scene][presets]") {
    const auto presets = listPresets();
    CHECK(presets.size() >= 12);
    for (const auto& p : presets) {
        INFO(p.path);
        CHECK_FALSE(p.title.en.empty());
        CHECK_FALSE(p.title.de.empty());
        CHECK_NOTHROW(loadScene(p.path));
    }
}
