// Student mode in the lab, end to end under xvfb-run (docs/exercises.md): with this build's exercises/ (the
// stubs) the banner names every exercise and the student's image is core's; with a deliberately
// wrong ex08 (lightlab_wrong_student: solutions/ plus tests/grading's ex08_degrees_as_radians) the
// inspector's first difference is the spot factor computed by ex08, the 3D view shows the student's
// image (not core's), and the heat map shows the ring between the wrong and the right cone, where a
// click identifies the pixel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "lab_process.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {

int runScriptWith(const std::string& binary, const std::string& name, const std::vector<Json>& actions,
                  const std::string& extraArgs = "") {
    return runLabWith(binary, "--script " + quote(writeScript(name, actions)) + " " + extraArgs,
                      tempPath(name + "_stderr.txt"));
}

std::vector<std::string> manifestIds() {
    const Json manifest = readJson(LIGHTLAB_SOURCE_DIR "/exercises/manifest.json");
    std::vector<std::string> ids;
    for (const auto& e : manifest["exercises"]) ids.push_back(e["id"].get<std::string>());
    return ids;
}

/// Rows [y0, height) of an image (the part of the 3D view below the banner).
Image rowsFrom(const Image& img, int y0) {
    Image out;
    out.width = img.width;
    out.height = std::max(0, img.height - y0);
    out.rgba.assign(img.rgba.begin() + std::ptrdiff_t(4) * img.width * std::min(y0, img.height), img.rgba.end());
    return out;
}

struct ViewRect {
    int x = 0, y = 0, w = 0, h = 0;
};
ViewRect viewRect(const Json& dump) {
    return {int(dump["view"]["image_rect"][0].get<double>()), int(dump["view"]["image_rect"][1].get<double>()),
            dump["view"]["render_size"][0].get<int>(), dump["view"]["render_size"][1].get<int>()};
}

/// How much of the 3D view below the banner shows `reference` (rendered at the view's size).
double matchBelowBanner(const Image& shot, const Json& dump, const Image& reference) {
    const ViewRect v = viewRect(dump);
    const Json& banner = dump["student"]["banner_rect"];
    REQUIRE(banner.is_array());
    const int below = int(std::ceil(banner[1].get<double>() + banner[3].get<double>())) + 2 - v.y;
    REQUIRE(below > 0);
    REQUIRE(below < v.h / 2);  // the banner leaves most of the picture visible
    return matchingFraction(shot, v.x, v.y + below, rowsFrom(reference, below), 1);
}

/// The window pixel at the centre of scene pixel (px, py) in a drawn rectangle [x, y, w, h].
std::pair<int, int> windowPixel(const Json& rect, const Json& sceneSize, int px, int py) {
    const double x = rect[0].get<double>() + (px + 0.5) * rect[2].get<double>() / sceneSize[0].get<double>();
    const double y = rect[1].get<double>() + (py + 0.5) * rect[3].get<double>() / sceneSize[1].get<double>();
    return {int(std::floor(x)), int(std::floor(y))};
}

}  // namespace

TEST_CASE("student mode with the stubs names every exercise in its banner and shows core's image",
          "[lab][xvfb][student]") {
    const std::string dumpFile = tempPath("student_stubs.json"), shotFile = tempPath("student_stubs.png");
    const std::string offFile = tempPath("student_stubs_off.json");
    std::remove(dumpFile.c_str());
    std::remove(offFile.c_str());
    REQUIRE(runScriptWith(LIGHTLAB_BIN, "student_stubs",
                          {act("set_preset", {{"name", "spot-light"}}),
                           act("pin", {{"x", 320}, {"y", 300}, {"follow_mouse", false}}),
                           act("dump_state", {{"file", dumpFile}}), act("screenshot", {{"file", shotFile}}),
                           act("key", {{"key", "S"}}), act("dump_state", {{"file", offFile}}), act("quit")},
                          "--student") == 0);  // --student on the command line, the key S turns it off
    const Json dump = readJson(dumpFile);
    const Json& s = dump["student"];
    REQUIRE(s["available"] == true);
    REQUIRE(s["on"] == true);
    CHECK(dump["render"]["impl"] == "student");
    CHECK(s["main_impl"] == "student");

    // Every exercise is a stub here: all missing, each named in the banner.
    const auto ids = manifestIds();
    REQUIRE(ids.size() >= 12);
    CHECK(s["missing"].get<std::vector<std::string>>() == ids);
    std::string banner;
    for (const auto& line : s["banner"]) banner += line.get<std::string>() + "\n";
    INFO("banner: " << banner);
    CHECK(banner.find("Not implemented yet") != std::string::npos);
    for (const auto& id : ids) CHECK(banner.find(id) != std::string::npos);
    CHECK(banner.find("equals core's") != std::string::npos);

    // The whole image checked against core's: nothing differs (core is used everywhere).
    const Json& check = s["check"];
    REQUIRE(check["ready"] == true);
    CHECK(check["size"] == Json::array({640, 480}));
    CHECK(check["covered_pixels"].get<int>() > 100000);
    CHECK(check["differing_pixels"] == 0);
    CHECK(check["non_finite_pixels"] == 0);
    CHECK(check["max_difference"].get<double>() < 1e-9);
    CHECK(check["issues"].empty());

    // The inspector: every value is core's, nothing differs.
    const Json& ins = s["inspector"];
    REQUIRE(ins["hit"] == true);
    CHECK(ins["first_difference"].is_null());
    REQUIRE(ins["values"].size() >= 10);
    for (const auto& v : ins["values"]) {
        CHECK(v["implemented"] == false);
        CHECK(v["differs"] == false);
    }

    // On screen, below the banner: core's explained image of the scene.
    const ViewRect v = viewRect(dump);
    const std::string reference = tempPath("student_stubs_core.png");
    REQUIRE(runCli("render spot-light -o " + quote(reference) + " --size " + std::to_string(v.w) + "x" +
                   std::to_string(v.h)) == 0);
    CHECK(matchBelowBanner(readPng(shotFile), dump, readPng(reference)) > 0.95);

    // S again: student mode off, core's usual path shades the view again, no banner.
    const Json off = readJson(offFile);
    CHECK(off["student"]["on"] == false);
    CHECK(off["render"]["impl"] != "student");
    CHECK_FALSE(off["student"].contains("banner"));
}

#ifdef LIGHTLAB_WRONG_STUDENT_BIN
TEST_CASE("student mode with a wrong ex08 marks the spot factor as the first difference and the heat map shows where",
          "[lab][xvfb][student]") {
    const std::string bin = LIGHTLAB_WRONG_STUDENT_BIN;
    // (320, 300): on the floor 12.5° from the spot's axis, inside the 25° cone but outside the 7.6° one
    // the wrong ex08 gives (std::cos(25) taken as radians); (320, 280): 6.8° from the axis, inside both.
    const std::string d1 = tempPath("student_wrong_3d.json"), s1 = tempPath("student_wrong_3d.png");
    const std::string d2 = tempPath("student_wrong_heat.json"), s2 = tempPath("student_wrong_heat.png");
    const std::string d3 = tempPath("student_wrong_diffuse.json");
    for (const auto& f : {d1, d2, d3}) std::remove(f.c_str());
    REQUIRE(runScriptWith(bin, "student_wrong",
                          {act("set_preset", {{"name", "spot-light"}}), act("student_mode", {{"on", true}}),
                           act("pin", {{"x", 320}, {"y", 300}, {"follow_mouse", false}}),
                           act("pin", {{"x", 320}, {"y", 280}, {"add", true}}), act("select_pin", {{"index", 0}}),
                           act("dump_state", {{"file", d1}}), act("screenshot", {{"file", s1}}),
                           act("main_view", {{"view", "student-difference"}}), act("wait_frames", {{"n", 2}}),
                           act("dump_state", {{"file", d2}}), act("screenshot", {{"file", s2}}),
                           act("student_mode", {{"on", true}, {"term", "diffuse"}}), act("dump_state", {{"file", d3}}),
                           act("quit")}) == 0);

    const Json dump = readJson(d1);
    const Json& s = dump["student"];
    REQUIRE(s["on"] == true);
    CHECK(s["missing"].empty());  // solutions/ everywhere but ex08: nothing falls back to core
    std::string banner;
    for (const auto& line : s["banner"]) banner += line.get<std::string>() + "\n";
    INFO("banner: " << banner);
    CHECK(banner.find("Every exercise is implemented") != std::string::npos);
    CHECK(banner.find("differ from core's") != std::string::npos);

    // The whole image: the ring between the cones differs, by up to what the spot delivers there.
    const Json& check = s["check"];
    REQUIRE(check["ready"] == true);
    CHECK(check["term"] == "total");
    CHECK(check["differing_pixels"].get<int>() > 5000);
    CHECK(check["differing_pixels"].get<int>() < check["covered_pixels"].get<int>() / 2);
    CHECK(check["max_difference"].get<double>() > 0.1);
    CHECK(check["non_finite_pixels"] == 0);

    // The inspector at pin 0: l, distance, attenuation (ex07, correct) agree; the spot factor is the
    // first difference, 0 where core has cos^10 α; what follows from it differs too but is not first.
    const Json& ins = s["inspector"];
    REQUIRE(ins["source"] == "pin");
    REQUIRE(ins["first_difference"].is_object());
    CHECK(ins["first_difference"]["quantity"] == "spot");
    CHECK(ins["first_difference"]["exercise"] == "ex08");
    CHECK(ins["first_difference"]["light"] == 0);
    const int first = ins["first_difference"]["index"];
    const Json& values = ins["values"];
    REQUIRE(first == 3);
    for (int i = 0; i < first; ++i) {
        CHECK(values[i]["implemented"] == true);
        CHECK(values[i]["differs"] == false);
    }
    CHECK(values[first]["student"].get<double>() == 0.0);
    CHECK(values[first]["reference"].get<double>() == Approx(0.7873).epsilon(1e-3));
    CHECK(values[first + 1]["quantity"] == "delivered");
    CHECK(values[first + 1]["differs"] == true);
    // Pin 1 lies inside both cones: no difference at all.
    REQUIRE(s["pins"].size() == 2);
    CHECK(s["pins"][1]["first_difference"].is_null());

    // The 3D view below the banner shows the student's image (the wrong program's own `render
    // --impl student`), and that is not core's.
    const ViewRect v = viewRect(dump);
    const std::string size = std::to_string(v.w) + "x" + std::to_string(v.h);
    const std::string studentRef = tempPath("student_wrong_render.png"), coreRef = tempPath("student_wrong_core.png");
    REQUIRE(runCliWith(bin, "render spot-light -o " + quote(studentRef) + " --impl student --size " + size) == 0);
    REQUIRE(runCli("render spot-light -o " + quote(coreRef) + " --size " + size) == 0);
    const Image shot = readPng(s1);
    const double asStudent = matchBelowBanner(shot, dump, readPng(studentRef));
    const double asCore = matchBelowBanner(shot, dump, readPng(coreRef));
    CHECK(asStudent > 0.95);
    CHECK(asCore < asStudent - 0.05);

    // The heat map as the main view: bright at pin 0 (a difference of about 0.3), black at pin 1.
    const Json heatDump = readJson(d2);
    CHECK(heatDump["main_view"] == "student-difference");
    const Json& rect = heatDump["student"]["heat_map_rect"];
    REQUIRE(rect.is_array());
    const Image heat = readPng(s2);
    const auto [x0, y0] = windowPixel(rect, heatDump["scene_size"], 320, 300);
    const auto [x1, y1] = windowPixel(rect, heatDump["scene_size"], 320, 280);
    const std::uint8_t* ring = heat.at(x0, y0);
    const std::uint8_t* inside = heat.at(x1, y1);
    INFO("heat at pin 0: " << int(ring[0]) << " " << int(ring[1]) << " " << int(ring[2])
                           << "; at pin 1: " << int(inside[0]) << " " << int(inside[1]) << " " << int(inside[2]));
    CHECK(ring[0] > 200);
    CHECK(ring[1] > 150);
    CHECK(std::max({inside[0], inside[1], inside[2]}) < 40);

    // The diffuse term's map differs too (the spot factor scales what reaches the diffuse term).
    const Json diffuse = readJson(d3)["student"]["check"];
    CHECK(diffuse["term"] == "diffuse");
    CHECK(diffuse["ready"] == true);
    CHECK(diffuse["differing_pixels"].get<int>() > 5000);

    // A click on the heat map pins that pixel, and the inspector then explains it.
    const std::string d4 = tempPath("student_wrong_click.json");
    std::remove(d4.c_str());
    REQUIRE(runScriptWith(bin, "student_wrong_click",
                          {act("set_preset", {{"name", "spot-light"}}), act("student_mode", {{"on", true}}),
                           act("main_view", {{"view", "student-difference"}}), act("wait_frames", {{"n", 3}}),
                           act("click", {{"x", x0}, {"y", y0}}), act("wait_frames", {{"n", 2}}),
                           act("dump_state", {{"file", d4}}), act("quit")}) == 0);
    const Json clicked = readJson(d4);
    REQUIRE(clicked["pins"].size() == 1);
    CHECK(std::abs(clicked["pins"][0]["pixel"][0].get<int>() - 320) <= 1);
    CHECK(std::abs(clicked["pins"][0]["pixel"][1].get<int>() - 300) <= 1);
    REQUIRE(clicked["student"]["pins"][0]["first_difference"].is_object());
    CHECK(clicked["student"]["pins"][0]["first_difference"]["exercise"] == "ex08");
}
#endif
