// The lab beyond the local model (docs/lab.md#beyond-the-local-model) end to end under xvfb-run,
// checked through the state dump's "global" object and the step-through; and the three presets
// rendered headless. Where the expectation is a shadow, it is derived here from the scene file's
// geometry (a segment from the surface point to the light through the ball), not taken from the lab.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "lab_process.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/scene_io.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {

lightlab::Scene presetScene(const std::string& file) {
    return lightlab::loadScene(std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/" + file);
}

/// The distance from point c to the segment a–b.
double distanceToSegment(const glm::dvec3& c, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double t = std::clamp(glm::dot(c - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(c - (a + t * ab));
}

struct Pixel {
    int x = -1, y = -1;
};

/// In the local-vs-global preset: the floor pixel whose way to the lamp passes closest to the
/// ball's centre (deep in its shadow), and the ball pixel facing the lamp most directly (lit).
void shadowAndLitPixels(Pixel& shadow, Pixel& lit) {
    const lightlab::Scene scene = presetScene("16-local-vs-global.json");
    const auto& lamp = std::get<lightlab::PointLight>(scene.lights.at(0).source);
    const auto& ball = std::get<lightlab::Sphere>(scene.objects.at(0).shape);
    double closest = 1e9, facing = -1;
    for (int y = 0; y < scene.height; y += 2)
        for (int x = 0; x < scene.width; x += 2) {
            const lightlab::PixelHit hit = lightlab::tracePixel(scene, x, y, scene.width, scene.height);
            if (!hit.hit()) continue;
            if (scene.objects[std::size_t(hit.object)].name == "floor") {
                const double d = distanceToSegment(ball.center, hit.position, lamp.position);
                if (d < closest) {
                    closest = d;
                    shadow = {x, y};
                }
            } else if (scene.objects[std::size_t(hit.object)].name == "ball") {
                const double c = glm::dot(hit.normal, glm::normalize(lamp.position - hit.position));
                if (c > facing) {
                    facing = c;
                    lit = {x, y};
                }
            }
        }
    REQUIRE(closest < 0.5 * ball.radius);
    REQUIRE(facing > 0.95);
}

Json pinAction(const Pixel& p) { return act("pin", {{"x", p.x}, {"y", p.y}, {"follow_mouse", false}}); }

bool hasStep(const Json& dump, const std::string& id) {
    for (const auto& s : dump["steps"]["all"])
        if (s["id"] == id) return true;
    return false;
}

}  // namespace

TEST_CASE("beyond the local model: the pinned pixel's visibility, indirect light and steps in the dump",
          "[lab][xvfb][global]") {
    Pixel shadow, lit;
    shadowAndLitPixels(shadow, lit);
    const std::vector<Json> script = {
        act("set_preset", {{"name", "local-vs-global"}}),
        act("global", {{"passes", 2}, {"pixel_samples", 256}}),
        pinAction(shadow),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_shadow.json")}}),
        pinAction(lit),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_lit.json")}}),
        act("set_variant", {{"name", "local-shadows"}}),
        pinAction(shadow),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_no_bounce.json")}}),
        act("global", {{"on", false}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_off.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("global_pixel", script) == 0);

    const Json inShadow = readJson(tempPath("global_shadow.json"));
    const Json& g = inShadow["global"];
    // A scene with a `global` object opens with the switch on, finished at the asked passes, at the
    // size the 3D view shows.
    CHECK(g["on"] == true);
    CHECK(g["settings"]["from_scene"] == true);
    CHECK(g["settings"]["bounces"] == -1);
    CHECK(g["view"]["passes"] == 2);
    CHECK(g["view"]["scale"] == 1);
    CHECK(g["view"]["size"] == inShadow["view"]["render_size"]);
    REQUIRE(g["pixel"].is_object());
    CHECK(g["pixel"]["pixel"] == Json::array({shadow.x, shadow.y}));
    CHECK(g["pixel"]["samples"] == 256);
    // The way to the lamp runs through the ball: V = 0, while the local model lights the point.
    CHECK(g["pixel"]["visibility"] == Json::array({0.0}));
    CHECK(inShadow["inspector"]["values"]["lights[0].diffuse"][0].get<double>() > 0.05);
    const double indirect = g["pixel"]["indirect"][0].get<double>();
    const double error = g["pixel"]["indirect_std_error"][0].get<double>();
    // Light bounced off the lit floor and ball reaches the shadow: more than its standard error.
    CHECK(indirect > 3 * error);
    CHECK(error > 0);
    CHECK(hasStep(inShadow, "visibility"));
    CHECK(hasStep(inShadow, "indirect"));
    CHECK(hasStep(inShadow, "global_sum"));

    const Json litDump = readJson(tempPath("global_lit.json"));
    CHECK(litDump["global"]["pixel"]["pixel"] == Json::array({lit.x, lit.y}));
    CHECK(litDump["global"]["pixel"]["visibility"] == Json::array({1.0}));

    // Shadows without bounces: the shadow stays, the indirect light is 0 and the step says so.
    const Json noBounce = readJson(tempPath("global_no_bounce.json"));
    CHECK(noBounce["variant"] == "local-shadows");
    CHECK(noBounce["global"]["settings"]["bounces"] == 0);
    CHECK(noBounce["global"]["pixel"]["visibility"] == Json::array({0.0}));
    CHECK(noBounce["global"]["pixel"]["indirect"] == Json::array({0.0, 0.0, 0.0}));

    // Switched off: the local model alone, no estimate, no steps beyond it.
    const Json off = readJson(tempPath("global_off.json"));
    CHECK(off["global"]["on"] == false);
    CHECK(off["global"]["view"].is_null());
    CHECK(off["global"]["pixel"].is_null());
    CHECK_FALSE(hasStep(off, "visibility"));
    CHECK_FALSE(hasStep(off, "indirect"));
}

TEST_CASE("beyond the local model: the comparison shows local against all bounces with their difference",
          "[lab][xvfb][global]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "local-vs-global"}}),
        act("global", {{"passes", 2}}),
        act("main_view", {{"view", "compare"}}),
        act("compare", {{"a", "local"}, {"b", "all-bounces"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_compare.json")}}),
        act("compare", {{"a", "local"}, {"b", "local-ambient"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("local_compare.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("global_compare", script) == 0);
    const Json dump = readJson(tempPath("global_compare.json"));
    CHECK(dump["global"]["compare"]["active"] == true);
    CHECK(dump["global"]["compare"]["a"].is_null());  // the local side is core's local image
    CHECK(dump["global"]["compare"]["b"]["passes"] == 2);
    CHECK(dump["global"]["compare"]["b"]["scale"] == 1);
    CHECK(dump["compare"]["ready"] == true);
    // Shadows and interreflection change the picture; the local side has no ambient, the global
    // side adds light everywhere but in the shadow, so some pixel differs clearly.
    CHECK(dump["compare"]["max_diff"].get<double>() > 0.1);
    CHECK(dump["compare"]["mean_diff"].get<double>() > 0);

    // Two local sides: the comparison is the local one, as for every other preset.
    const Json local = readJson(tempPath("local_compare.json"));
    CHECK(local["global"]["compare"]["active"] == false);
    CHECK(local["compare"]["ready"] == true);
    // local vs local + ambient differ by r_d ∘ I_a at most: 0.75 · 0.12 on the ball, 0.7 · 0.12 on the
    // floor (to the fast path's float precision).
    CHECK(local["compare"]["max_diff"].get<double>() == Approx(0.75 * 0.12).margin(1e-5));
}

TEST_CASE("how much ambient: the lab fits I_a to the global image and shows the error that remains",
          "[lab][xvfb][global]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "how-much-ambient"}}),
        act("global", {{"passes", 2}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("global_fit.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("global_fit", script) == 0);
    const Json dump = readJson(tempPath("global_fit.json"));
    const Json& fit = dump["global"]["fit"];
    REQUIRE(fit.is_object());
    // The least-squares optimum over I_a >= 0 includes I_a = 0, so it cannot be worse than no ambient;
    // the global image is brighter than the local one without ambient (it adds indirect light), so
    // the fitted I_a is positive in every channel.
    CHECK(fit["rms_error"].get<double>() <= fit["rms_error_without_ambient"].get<double>());
    for (int c = 0; c < 3; ++c) CHECK(fit["ambient"][c].get<double>() > 0);
    const int w = dump["view"]["render_size"][0].get<int>(), h = dump["view"]["render_size"][1].get<int>();
    CHECK(fit["pixels"].get<int>() > 0);
    CHECK(fit["pixels"].get<int>() <= w * h);
}

TEST_CASE("the presets beyond the local model render headless, every variant", "[lab][global]") {
    for (const std::string file : {"16-local-vs-global.json", "17-colour-bleeding.json", "18-how-much-ambient.json"}) {
        const lightlab::Scene scene = presetScene(file);
        REQUIRE(scene.global);
        std::vector<std::string> variants = {""};
        for (const auto& v : scene.variants) variants.push_back(v.name);
        for (const auto& v : variants) {
            INFO(file << " variant " << v);
            const std::string out = tempPath("headless_" + file + "_" + v + ".png");
            std::remove(out.c_str());
            const std::string variant = v.empty() ? "" : " --variant " + v;
            // --passes is for a scene with a `global` object only; the local variants render as before.
            const bool global = v.empty() || scene.findVariant(v)->scene->global.has_value();
            REQUIRE(runCli("render " + quote(std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/" + file) + variant +
                           (global ? " --passes 1" : "") + " --size 80x60 -o " + quote(out)) == 0);
            const Image img = readPng(out);
            CHECK(img.width == 80);
            CHECK(img.height == 60);
        }
    }
}
