// The scene's `global` object (docs/scene-format.md#global): defaults, round trip, bad input.
#include <catch2/catch.hpp>

#include <string>

#include "lightlab/global/global_settings.hpp"
#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/global/progressive_render.hpp"
#include "lightlab/scene_io.hpp"

using namespace lightlab;

namespace {
const std::string kBase = R"({"objects": [{"shape": "sphere"}], "lights": [{"type": "point", "position": [0, 3, 3]}])";
Scene withGlobal(const std::string& global) { return parseScene(kBase + ", \"global\": " + global + "}", "g.json"); }
/// The message of the InputError that parsing `global` throws ("" when it parses).
std::string errorOf(const std::string& global) {
    try {
        withGlobal(global);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("global settings: absent means none, present with every default") {
    REQUIRE_FALSE(parseScene(kBase + "}", "g.json").global.has_value());
    const Scene scene = withGlobal("{}");
    REQUIRE(scene.global.has_value());
    const global::GlobalSettings& g = *scene.global;
    CHECK(g.shadows);
    CHECK(g.bounces == 0);
    CHECK(g.rouletteAfter == 3);
    CHECK(g.samples == 1);
    CHECK(g.passes == 64);
    CHECK(g.areaShadowSamples == 16);
    CHECK(g.seed == 0);
    CHECK(g.ambient);  // kept where no bounce replaces it
    CHECK(isBlack(g.surfaceEmission));
    CHECK_FALSE(withGlobal(R"({"bounces": 1})").global->ambient);
    CHECK_FALSE(withGlobal(R"({"bounces": -1})").global->ambient);
    CHECK(withGlobal(R"({"bounces": -1, "ambient": true})").global->ambient);
}

TEST_CASE("global settings: every field is read and written back") {
    const Scene scene = withGlobal(R"({"shadows": false, "bounces": 4, "roulette_after": 2, "samples": 3,
        "passes": 5, "area_shadow_samples": 9, "seed": 18446744073709551615, "ambient": true,
        "surface_emission": [0.1, 0.2, 0.3]})");
    const global::GlobalSettings& g = *scene.global;
    CHECK_FALSE(g.shadows);
    CHECK(g.bounces == 4);
    CHECK(g.rouletteAfter == 2);
    CHECK(g.samples == 3);
    CHECK(g.passes == 5);
    CHECK(g.areaShadowSamples == 9);
    CHECK(g.seed == 18446744073709551615ull);
    CHECK(g.ambient);
    CHECK(g.surfaceEmission == Color(0.1, 0.2, 0.3));
    const Scene again = parseScene(sceneToJson(scene), "again.json");
    REQUIRE(again.global.has_value());
    CHECK(again.global->bounces == 4);
    CHECK(again.global->seed == g.seed);
    CHECK(again.global->surfaceEmission == g.surfaceEmission);
    CHECK(again.global->ambient == g.ambient);
}

TEST_CASE("global settings: bad values name the file, the field and the value") {
    auto names = [](const std::string& message, const std::string& field, const std::string& value) {
        INFO(message);
        CHECK(message.find("g.json") != std::string::npos);
        CHECK(message.find(field) != std::string::npos);
        CHECK(message.find(value) != std::string::npos);
    };
    names(errorOf(R"({"samples": -2})"), "global.samples", "-2");
    names(errorOf(R"({"samples": 0})"), "global.samples", "0");
    names(errorOf(R"({"bounces": -2})"), "global.bounces", "-2");
    names(errorOf(R"({"bounces": 1.5})"), "global.bounces", "1.5");
    names(errorOf(R"({"passes": 0})"), "global.passes", "0");
    names(errorOf(R"({"roulette_after": -1})"), "global.roulette_after", "-1");
    names(errorOf(R"({"area_shadow_samples": 0})"), "global.area_shadow_samples", "0");
    names(errorOf(R"({"seed": 1.5})"), "global.seed", "1.5");
    names(errorOf(R"({"seed": -1})"), "global.seed", "-1");
    names(errorOf(R"({"seed": "7"})"), "global.seed", "\"7\"");
    names(errorOf(R"({"shadows": 1})"), "global.shadows", "1");
    names(errorOf(R"({"bounce": 1})"), "global.bounce", "unknown field");
    names(errorOf(R"({"surface_emission": [1, -1, 0]})"), "global.surface_emission", "negative");
    names(errorOf(R"(true)"), "global", "true");
}

TEST_CASE("global settings: a scene with spectra cannot have global") {
    const std::string text = kBase + R"(, "spectral": {}, "global": {}})";
    REQUIRE_THROWS_WITH(parseScene(text, "s.json"), Catch::Contains("s.json: global") && Catch::Contains("spectra"));
}

TEST_CASE("global settings: code that builds settings by hand gets the same checks") {
    Scene scene = parseScene(kBase + "}", "g.json");
    global::GlobalSettings bad;
    bad.samples = 0;
    REQUIRE_THROWS_WITH(global::ProgressiveRender(scene, bad),
                        Catch::Contains("global.samples") && Catch::Contains("0"));
    bad = {};
    bad.bounces = -3;
    REQUIRE_THROWS_WITH(global::estimatePixel(scene, bad, 0, 0, 1), Catch::Contains("global.bounces"));
    const global::GlobalSettings good;
    REQUIRE_THROWS_WITH(global::estimatePixel(scene, good, scene.width, 0, 1), Catch::Contains("outside"));
    REQUIRE_THROWS_WITH(global::estimatePixel(scene, good, 0, 0, 0), Catch::Contains("0 samples"));
    REQUIRE_THROWS_AS(global::ProgressiveRender(scene, good, 0, 10), std::invalid_argument);
    global::ProgressiveRender render(scene, good, 4, 4);
    REQUIRE_THROWS_AS(render.addPasses(-1), std::invalid_argument);
}
