// The lab end to end under xvfb-run (docs/lab.md): every preset opens and
// screenshots; the screenshot shows core's image where the state dump says the 3D view is; pinning a
// pixel and stepping gives the numbers `lightlab shade --pixel` prints; dragging a light changes the
// image; a broken scene file leaves the lab running with the message shown; languages, presentation
// mode and the comparison. Each test case starts the lab once with a script.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "lab_process.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {

/// Run a script (lines of JSON) in the lab; returns the exit status.
/// Compare every number the dump's inspector rows share with `lightlab shade`'s JSON.
int compareWithShade(const Json& values, const Json& shade) {
    int compared = 0;
    auto same = [&](const std::string& key, const Json& a, const Json& b) {
        INFO(key << ": lab " << a.dump() << " vs shade " << b.dump());
        if (b.is_null()) {
            CHECK(a.is_null());  // infinite distance (directional light) on both sides
        } else if (b.is_number()) {
            REQUIRE(a.is_number());
            CHECK(a.get<double>() == Approx(b.get<double>()).epsilon(1e-12).margin(1e-12));
        } else {
            REQUIRE(a.is_array());
            REQUIRE(a.size() == b.size());
            for (std::size_t i = 0; i < b.size(); ++i)
                CHECK(a[i].get<double>() == Approx(b[i].get<double>()).epsilon(1e-12).margin(1e-12));
        }
        ++compared;
    };
    for (const char* key :
         {"x", "n", "e", "n_dot_e", "ambient", "diffuse", "specular", "total", "display", "display_8bit"}) {
        REQUIRE(values.contains(key));
        same(key, values[key], shade[key]);
    }
    for (std::size_t j = 0; j < shade["lights"].size(); ++j) {
        const Json& l = shade["lights"][j];
        for (const char* field : {"l", "r", "h", "distance", "n_dot_l", "r_dot_e", "n_dot_h", "n_dot_l_clamped",
                                  "specular_base", "specular_factor", "phi_deg", "theta_deg", "attenuation", "spot",
                                  "cos_alpha", "delivered", "diffuse", "specular"}) {
            const std::string key = "lights[" + std::to_string(j) + "]." + field;
            REQUIRE(values.contains(key));
            same(key, values[key], l[field]);
        }
    }
    return compared;
}

std::vector<lightlab::PresetInfo> presets() {
    setenv("LIGHTLAB_SCENES", LIGHTLAB_SOURCE_DIR "/scenes", 1);
    return lightlab::listPresets();
}

}  // namespace

TEST_CASE("every preset opens and screenshots and the 3D view shows core's image of it", "[lab][xvfb]") {
    const auto list = presets();
    REQUIRE(list.size() >= 12);
    std::vector<Json> script;
    for (std::size_t i = 0; i < list.size(); ++i) {
        script.push_back(act("set_preset", {{"name", list[i].name}}));
        script.push_back(act("dump_state", {{"file", tempPath("preset_" + std::to_string(i) + ".json")}}));
        script.push_back(act("screenshot", {{"file", tempPath("preset_" + std::to_string(i) + ".png")}}));
    }
    script.push_back(act("quit"));
    REQUIRE(runScript("all_presets", script) == 0);

    for (std::size_t i = 0; i < list.size(); ++i) {
        INFO("preset " << list[i].name);
        const Json dump = readJson(tempPath("preset_" + std::to_string(i) + ".json"));
        CHECK(dump["error"].is_null());
        CHECK(dump["preset"] == list[i].name);
        CHECK(dump["title"] == list[i].title.en);
        CHECK(dump["render"]["refined"] == true);
        const Image shot = readPng(tempPath("preset_" + std::to_string(i) + ".png"));
        CHECK(shot.width == 1600);
        CHECK(shot.height == 900);
        // Core renders the same camera at the size the lab drew; the screenshot must show it there.
        const int x0 = dump["view"]["image_rect"][0], y0 = dump["view"]["image_rect"][1];
        const int w = dump["view"]["render_size"][0], h = dump["view"]["render_size"][1];
        const std::string reference = tempPath("preset_ref_" + std::to_string(i) + ".png");
        // Beyond the local model the view shows core's global image, which only the explained path renders.
        const std::string impl =
            dump["global"]["on"] == true ? "" : " --impl " + dump["render"]["impl"].get<std::string>();
        REQUIRE(runCli("render " + quote(list[i].path) + " -o " + quote(reference) + " --size " + std::to_string(w) +
                       "x" + std::to_string(h) + impl) == 0);
        Image ref = readPng(reference);
        REQUIRE(ref.width == w);
        if (dump["global"]["on"] == true) {
            // The caption beyond the local model (passes, the fitted ambient) covers the bottom rows.
            ref.height = h * 3 / 4;
            ref.rgba.resize(4 * std::size_t(w) * std::size_t(ref.height));
        }
        // Light markers and labels cover a few percent; everything else is core's pixels.
        CHECK(matchingFraction(shot, x0, y0, ref, 1) > 0.95);
        // Shifted by 40 pixels the picture no longer lines up (so the check above can fail).
        CHECK(matchingFraction(shot, x0 + 40, y0, ref, 1) < matchingFraction(shot, x0, y0, ref, 1));
    }
}

TEST_CASE("the command line with --preset --lang --screenshot --frames renders and saves the window", "[lab][xvfb]") {
    const std::string shot = tempPath("cli_shot.png");
    std::remove(shot.c_str());
    REQUIRE(runLab("--preset phong-table --lang de --screenshot " + quote(shot) + " --frames 4") == 0);
    const Image img = readPng(shot);
    CHECK(img.width == 1600);
    CHECK(img.height == 900);
    const std::string bad = tempPath("cli_bad.png");
    std::remove(bad.c_str());
    CHECK(runLab("--preset no-such-preset --frames 2 --screenshot " + quote(bad)) == 1);  // bad input, no window
    CHECK_FALSE(std::filesystem::exists(bad));
    CHECK(runLab("--lang fr") == 2);  // a usage error, before any window
}

TEST_CASE("pinning a pixel and stepping shows exactly the numbers of `lightlab shade --pixel`", "[lab][xvfb]") {
    struct Case {
        std::string preset;
        int x, y;
    };
    // Point lights with attenuation, a spot, a goniometric table, an area light, Phong and Blinn-Phong.
    const std::vector<Case> cases = {{"superposition", 300, 260},
                                     {"spot-light", 320, 330},
                                     {"goniometric", 320, 300},
                                     {"phong-vs-blinn-phong", 300, 200},
                                     {"area-light", 330, 300}};
    std::vector<Json> script;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        script.push_back(act("set_preset", {{"name", cases[i].preset}}));
        if (i == 0)
            script.push_back(act("click_pixel", {{"x", cases[i].x}, {"y", cases[i].y}}));  // the real mouse path
        else
            script.push_back(act("pin", {{"x", cases[i].x}, {"y", cases[i].y}}));
        script.push_back(act("step", {{"n", 5}}));
        script.push_back(act("dump_state", {{"file", tempPath("pin_" + std::to_string(i) + ".json")}}));
    }
    script.push_back(act("quit"));
    REQUIRE(runScript("pins", script) == 0);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        INFO(cases[i].preset << " pixel " << cases[i].x << "," << cases[i].y);
        const Json dump = readJson(tempPath("pin_" + std::to_string(i) + ".json"));
        REQUIRE(dump["pins"].size() == 1);
        const Json& pin = dump["pins"][0];
        CHECK(pin["pixel"] == Json::array({cases[i].x, cases[i].y}));
        REQUIRE(pin["hit"] == true);
        const std::string shadeFile = tempPath("shade_" + std::to_string(i) + ".json");
        REQUIRE(runCli("shade " + cases[i].preset + " --pixel " + std::to_string(cases[i].x) + "," +
                           std::to_string(cases[i].y),
                       shadeFile) == 0);
        const Json shade = readJson(shadeFile);
        CHECK(pin["object"] == shade["object"]);
        CHECK(compareWithShade(pin["values"], shade) >= 10 + 18);
        // The step-through went 5 steps on: hit, eye, ambient, light, attenuation, then the spot factor
        // (a goniometric light's table look-up in its place; an area light has none: its n·l toward
        // the centre comes next).
        CHECK(dump["steps"]["index"] == 5);
        CHECK(dump["steps"]["all"][0]["id"] == "hit");
        CHECK(dump["steps"]["current"]["id"] == dump["steps"]["all"][5]["id"]);
        CHECK(dump["steps"]["current"]["id"] == (cases[i].preset == "area-light"    ? "n_dot_l"
                                                 : cases[i].preset == "goniometric" ? "table"
                                                                                    : "spot"));
        CHECK(dump["steps"]["all"].back()["id"] == "display");
        CHECK(dump["formula"]["highlighted"].size() >= 1);
        CHECK(dump["cross_section"]["lobe"].size() == 10);
    }
}

TEST_CASE(
    "dragging a light by its marker or by the script action moves it and changes the image and the edited scene saves",
    "[lab][xvfb]") {
    std::vector<Json> script = {
        act("set_preset", {{"name", "point-vs-directional"}}),
        act("dump_state", {{"file", tempPath("drag_0.json")}}),
        act("screenshot", {{"file", tempPath("drag_0.png")}}),
        act("drag_gizmo", {{"light", "bulb"}, {"to_pixel", Json::array({150, 120})}, {"frames", 8}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("drag_1.json")}}),
        act("screenshot", {{"file", tempPath("drag_1.png")}}),
        act("drag_light", {{"light", 0}, {"position", Json::array({-1.5, 1.0, 1.5})}}),
        act("add_light", {{"type", "spot"}}),
        act("dump_state", {{"file", tempPath("drag_2.json")}}),
        act("save_scene", {{"path", tempPath("drag_saved.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("drag", script) == 0);
    const Json before = readJson(tempPath("drag_0.json")), after = readJson(tempPath("drag_1.json"));
    const Json moved = readJson(tempPath("drag_2.json"));
    CHECK(before["lights"][0]["position"] != after["lights"][0]["position"]);
    CHECK(moved["lights"][0]["position"] == Json::array({-1.5, 1.0, 1.5}));
    REQUIRE(moved["lights"].size() == 2);
    CHECK(moved["lights"][1]["type"] == "spot");
    // What was saved is the scene as edited, and core reads it back.
    const lightlab::Scene saved = lightlab::loadScene(tempPath("drag_saved.json"));
    REQUIRE(saved.lights.size() == 2);
    CHECK(std::get<lightlab::PointLight>(saved.lights[0].source).position.x == Approx(-1.5));
    CHECK(std::holds_alternative<lightlab::SpotLight>(saved.lights[1].source));
    // The bulb is now under the pixel it was dragged to (scene pixels).
    lightlab::Scene scene =
        lightlab::loadScene(std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/01-point-vs-directional.json");
    const auto& p = after["lights"][0]["position"];
    double px = 0, py = 0;
    REQUIRE(scene.camera.projectToPixel({p[0], p[1], p[2]}, scene.width, scene.height, px, py));
    CHECK(px == Approx(150.5).margin(2.5));
    CHECK(py == Approx(120.5).margin(2.5));
    const Image a = readPng(tempPath("drag_0.png")), b = readPng(tempPath("drag_1.png"));
    const int x0 = before["view"]["image_rect"][0], y0 = before["view"]["image_rect"][1];
    const int w = before["view"]["render_size"][0], h = before["view"]["render_size"][1];
    CHECK(changedFraction(a, b, x0, y0, w, h, 8) > 0.05);
    CHECK(changedFraction(a, a, x0, y0, w, h, 0) == 0);
}

TEST_CASE("a broken scene file leaves the lab running with the scene as it was and the message shown", "[lab][xvfb]") {
    const std::string broken = tempPath("broken_scene.json");
    writeText(broken,
              R"({"camera": {"position": [0, 0, 5]}, "lights": [{"type": "point", "name": "p", "position": [1, 1, 1],
      "intensity": [1, 1, 1], "attenuation": [0, 0, 0]}], "objects": []})");
    const std::string notJson = tempPath("not_json.json");
    writeText(notJson, "{ this is not json");
    std::vector<Json> script = {
        act("set_preset", {{"name", "phong-table"}}),
        act("load_scene", {{"path", broken}}),
        act("dump_state", {{"file", tempPath("broken_1.json")}}),
        act("screenshot", {{"file", tempPath("broken_1.png")}}),
        act("load_scene", {{"path", notJson}}),
        act("pin", {{"x", 200}, {"y", 200}}),
        act("dump_state", {{"file", tempPath("broken_2.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("broken", script) == 0);
    const Json d1 = readJson(tempPath("broken_1.json"));
    REQUIRE(d1["error"].is_string());
    const std::string message = d1["error"];
    CHECK(message.find(broken) != std::string::npos);
    CHECK(message.find("lights[0].attenuation") != std::string::npos);
    CHECK(d1["preset"] == "phong-table");
    CHECK(d1["title"] == "The Phong table");
    const Json d2 = readJson(tempPath("broken_2.json"));
    CHECK(d2["error"].get<std::string>().find(notJson) != std::string::npos);
    CHECK(d2["preset"] == "phong-table");
    CHECK(d2["pins"][0]["hit"] == true);  // still working after two bad files
    // The banner is on screen: dark red at the top of the 3D view.
    const Image shot = readPng(tempPath("broken_1.png"));
    const int y = int(d1["view"]["image_rect"][1].get<double>()) + 12;
    const auto* px = shot.at(400, y);
    CHECK(int(px[0]) > 90);
    CHECK(int(px[1]) < 60);
}

TEST_CASE("English and German - every text exists in both and German sentences are German", "[lab][xvfb][i18n]") {
    std::vector<Json> script;
    for (const char* lang : {"en", "de"}) {
        script.push_back(act("set_lang", {{"lang", lang}}));
        script.push_back(act("set_preset", {{"name", "spot-light"}}));
        script.push_back(act("pin", {{"x", 320}, {"y", 330}}));
        for (const char* tab : {"steps", "values", "pins", "editor", "terms", "table", "compare"})
            script.push_back(act("tab", {{"name", tab}}));
        script.push_back(act("key", {{"key", "F1"}}));
        script.push_back(act("presentation", {{"on", true}}));
        script.push_back(act("wait_frames", {{"n", 1}}));
        script.push_back(act("presentation", {{"on", false}}));
        script.push_back(act("key", {{"key", "F1"}}));
        script.push_back(act("dump_state", {{"file", tempPath(std::string("lang_") + lang + ".json")}}));
    }
    script.push_back(act("quit"));
    REQUIRE(runScript("languages", script) == 0);
    const Json en = readJson(tempPath("lang_en.json")), de = readJson(tempPath("lang_de.json"));
    CHECK(en["missing_translations"].empty());
    CHECK(de["missing_translations"].empty());
    CHECK(de["lang"] == "de");
    CHECK(de["title"] == "Strahler: cos^n-Abfall und Öffnungswinkel");
    CHECK(de["steps"]["all"][0]["sentence"].get<std::string>().find("trifft") != std::string::npos);
    CHECK(en["steps"]["all"][0]["sentence"].get<std::string>().find("hits") != std::string::npos);
}

TEST_CASE("presets open by key and presentation mode steps through them with the arrow keys", "[lab][xvfb]") {
    std::vector<Json> script = {
        act("key", {{"key", "3"}}),
        act("dump_state", {{"file", tempPath("keys_0.json")}}),
        act("key", {{"key", "P"}}),
        act("key", {{"key", "Right"}}),
        act("dump_state", {{"file", tempPath("keys_1.json")}}),
        act("screenshot", {{"file", tempPath("keys_1.png")}}),
        act("key", {{"key", "Left"}}),
        act("key", {{"key", "Left"}}),
        act("dump_state", {{"file", tempPath("keys_2.json")}}),
        act("key", {{"key", "Escape"}}),
        act("key", {{"key", "PageDown"}}),
        act("dump_state", {{"file", tempPath("keys_3.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("keys", script) == 0);
    const auto list = presets();
    const Json k0 = readJson(tempPath("keys_0.json")), k1 = readJson(tempPath("keys_1.json"));
    const Json k2 = readJson(tempPath("keys_2.json")), k3 = readJson(tempPath("keys_3.json"));
    CHECK(k0["preset"] == list[2].name);
    CHECK(k0["presentation"] == false);
    CHECK(k1["presentation"] == true);
    CHECK(k1["preset"] == list[3].name);
    CHECK(k1["view"]["image_rect"][2].get<double>() > 1000);  // panels hidden: the view fills the window
    CHECK(k2["preset"] == list[1].name);
    CHECK(k3["presentation"] == false);
    CHECK(k3["preset"] == list[2].name);
}

TEST_CASE(
    "the comparison of two variants shows their difference and a variant against itself shows none beyond rounding",
    "[lab][xvfb]") {
    std::vector<Json> script = {
        act("set_preset", {{"name", "point-vs-directional"}}),
        act("compare", {{"a", "point"}, {"b", "directional"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("compare_0.json")}}),
        act("compare", {{"a", "point"}, {"b", "point"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("compare_1.json")}}),
        act("main_view", {{"view", "compare"}}),
        act("compare", {{"a", "point"}, {"b", "directional"}}),
        act("screenshot", {{"file", tempPath("compare_main.png")}}),
        act("quit"),
    };
    REQUIRE(runScript("compare", script) == 0);
    const Json c0 = readJson(tempPath("compare_0.json")), c1 = readJson(tempPath("compare_1.json"));
    CHECK(c0["compare"]["ready"] == true);
    CHECK(c0["compare"]["max_diff"].get<double>() > 0.05);
    CHECK(c1["compare"]["ready"] == true);
    // The same scene on both sides: nothing but float rounding of the fast path (its SIMD batches
    // fall differently on the bands the two images were refined in).
    CHECK(c1["compare"]["max_diff"].get<double>() < 1e-5);
}

TEST_CASE("a bad script is refused before the window opens and names the line", "[lab][xvfb]") {
    const std::string path = tempPath("bad_script.jsonl");
    writeText(path, "{\"action\": \"pin\", \"x\": 1, \"y\": 2}\n{\"action\": \"fly\"}\n");
    const std::string err = tempPath("bad_script.err");
    CHECK(runLab("--script " + quote(path), err) == 1);
    const std::string message = readText(err);
    CHECK(message.find("line 2") != std::string::npos);
    CHECK(message.find("\"fly\" is not an action") != std::string::npos);
    // A script action that fails at run time (pixel outside the image) makes the run fail too.
    CHECK(runScript("outside", {act("set_preset", {{"name", "phong-table"}}), act("pin", {{"x", 5000}, {"y", 1}}),
                                act("quit")}) == 1);
}

TEST_CASE("dragging the light's handle in the 2D cross-section moves the light around the point",
          "[lab][xvfb][cross]") {
    std::vector<Json> script = {
        act("set_preset", {{"name", "point-vs-directional"}}),
        act("cross_plane", {{"plane", "n-e"}}),
        act("pin", {{"x", 300}, {"y", 200}, {"follow_mouse", false}}),
        act("dump_state", {{"file", tempPath("cross_0.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("cross_0", script) == 0);
    const Json before = readJson(tempPath("cross_0.json"));
    const Json& c = before["cross_section"];
    REQUIRE(c["light_handle"].is_array());
    const double ox = c["origin"][0], hx = c["light_handle"][0], hy = c["light_handle"][1];
    // The same start, then the handle dragged to its mirror image across n (the plot's vertical axis).
    script.pop_back();
    script.push_back(
        act("drag", {{"from", Json::array({hx, hy})}, {"to", Json::array({2 * ox - hx, hy})}, {"frames", 6}}));
    script.push_back(act("dump_state", {{"file", tempPath("cross_1.json")}}));
    script.push_back(act("quit"));
    REQUIRE(runScript("cross_1", script) == 0);
    const Json after = readJson(tempPath("cross_1.json"));

    auto vec = [](const Json& j) { return lightlab::Vec3(j[0], j[1], j[2]); };
    const lightlab::Vec3 x = vec(before["pins"][0]["values"]["x"]), n = vec(before["pins"][0]["values"]["n"]);
    const lightlab::Vec3 u = vec(c["u"]), b = glm::cross(u, n);
    const lightlab::Vec3 p0 = vec(before["lights"][0]["position"]), p1 = vec(after["lights"][0]["position"]);
    const lightlab::Vec3 l0 = vec(before["pins"][0]["values"]["lights[0].l"]),
                         l1 = vec(after["pins"][0]["values"]["lights[0].l"]);
    CHECK(glm::length(p1 - p0) > 0.5);
    CHECK(glm::length(p1 - x) == Approx(glm::length(p0 - x)).epsilon(1e-6));  // its distance from x is kept
    CHECK(glm::dot(l0, u) > 0.1);
    CHECK(glm::dot(l1, u) < -0.1);                                   // now on the other side of n
    CHECK(glm::dot(l1, b) == Approx(glm::dot(l0, b)).margin(1e-6));  // its part out of the plane is kept
    CHECK(glm::dot(l1, n) == Approx(glm::dot(l0, n)).margin(0.03));  // mirrored: about the same φ
}
