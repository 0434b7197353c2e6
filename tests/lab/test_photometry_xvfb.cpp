// The lab's views of goniometric and area lights (docs/lab.md#goniometric-and-area-lights) end to end under xvfb-run: the Light tab's
// polar diagram holds the IES file's own candela values in the right C-planes and draws them where
// the dump says, with the file's declared and integrated lumens; the solid is drawn around the light
// while the tab is open; the pinned pixel's area-light samples are core's, drawn on the lights, and
// the inspector's closed form and sampled diffuse terms are `lightlab shade`'s numbers.
#include <catch2/catch.hpp>

#include <map>

#include <cmath>
#include <cstdio>

#include "lab_process.hpp"
#include "lightlab/photometry/area_sampling.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {

/// The file's own value at (C, V), multipliers applied (C a listed angle, or its mirror image for the
/// bilateral file: I(360° − C) = I(C)); 0 beyond the listed vertical angles.
double rawCandela(const lightlab::IesFile& f, double c, double v) {
    if (c > 180) c = 360 - c;
    std::size_t ih = f.horizontalDeg.size(), iv = f.verticalDeg.size();
    for (std::size_t i = 0; i < f.horizontalDeg.size(); ++i)
        if (std::abs(f.horizontalDeg[i] - c) < 1e-9) ih = i;
    for (std::size_t i = 0; i < f.verticalDeg.size(); ++i)
        if (std::abs(f.verticalDeg[i] - v) < 1e-9) iv = i;
    if (v > f.verticalDeg.back()) return 0;
    REQUIRE(ih < f.horizontalDeg.size());
    REQUIRE(iv < f.verticalDeg.size());
    return f.candela[ih * f.verticalDeg.size() + iv] * f.candelaScale();
}

/// Any pixel within `r` of (x, y) for which `pred(rgb)` holds.
template <class Pred> bool pixelNear(const Image& img, double x, double y, int r, Pred pred) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int px = int(std::lround(x)) + dx, py = int(std::lround(y)) + dy;
            if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
            if (pred(img.at(px, py))) return true;
        }
    return false;
}

}  // namespace

TEST_CASE("the Light tab draws the IES file's candela values in the chosen C-planes and names the file and its lumens",
          "[lab][xvfb][photometry]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "ies-profiles"}}),
        act("photometry", {{"light", "ael-roadway"}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("gonio_0.json")}}),
        act("screenshot", {{"file", tempPath("gonio_0.png")}}),
        act("photometry", {{"plane_deg", 65}, {"interpolation", "nearest"}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("gonio_1.json")}}),
        act("screenshot", {{"file", tempPath("gonio_1.png")}}),
        act("photometry", {{"solid_in_view", false}}),
        act("dump_state", {{"file", tempPath("gonio_2.json")}}),
        act("photometry", {{"solid_in_view", true}}),
        act("tab", {{"name", "terms"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("gonio_3.json")}}),
        act("set_lang", {{"lang", "de"}}),
        act("tab", {{"name", "light"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("gonio_de.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("gonio", script) == 0);
    const Json d0 = readJson(tempPath("gonio_0.json")), d1 = readJson(tempPath("gonio_1.json"));
    const Json d2 = readJson(tempPath("gonio_2.json")), d3 = readJson(tempPath("gonio_3.json"));
    const Json de = readJson(tempPath("gonio_de.json"));
    const lightlab::IesFile ies = lightlab::loadIes(LIGHTLAB_SOURCE_DIR "/data/ies/ael_asa_roadway_ASA_15M_R2.ies");

    const Json& g0 = d0["photometry"]["goniometric"];
    REQUIRE(g0.is_object());
    CHECK(d0["photometry"]["tab_open"] == true);
    CHECK(g0["name"] == "ael-roadway");
    CHECK(g0["ies"] == "../data/ies/ael_asa_roadway_ASA_15M_R2.ies");
    CHECK(g0["interpolation"] == "bilinear");
    // The lumens: what the file declares, and the flux `lightlab check` prints (9560.8 lm, 73.5 %).
    CHECK(g0["declared_lumens"].get<double>() == Approx(13000));
    CHECK(g0["declared_lumens"].get<double>() == Approx(ies.declaredLampLumens()));
    const std::string checkOut = tempPath("gonio_check.txt");
    REQUIRE(runCli("check " + quote(LIGHTLAB_SOURCE_DIR "/data/ies/ael_asa_roadway_ASA_15M_R2.ies"), checkOut) == 0);
    const std::string text = readText(checkOut);
    const auto at = text.find("luminous flux:");
    REQUIRE(at != std::string::npos);
    const double printed = std::stod(text.substr(text.find_first_of("0123456789", at)));
    CHECK(g0["integrated_lumens_bilinear"].get<double>() == Approx(printed).margin(0.06));
    CHECK(g0["integrated_lumens"].get<double>() == Approx(g0["integrated_lumens_bilinear"].get<double>()));

    // The sections are the file's values: C0 on the right (+angle), C180 on the left, C90 / C270 the second pair.
    auto checkSection = [&](const Json& section, double cRight, double cLeft) {
        INFO("section C" << cRight << "-C" << cLeft);
        CHECK(section["c_deg"].get<double>() == Approx(cRight));
        CHECK(section["opposite_c_deg"].get<double>() == Approx(cLeft));
        REQUIRE(section["points"].size() == 37);  // every 10th of 361 angles from −180° to 180°
        int compared = 0;
        for (const auto& p : section["points"]) {
            const double a = p["angle_deg"].get<double>();
            const double v = std::abs(a);
            if (v > 90 + 1e-9 || std::abs(a) < 1e-9) continue;  // beyond the file's angles, and the nadir (both sides)
            INFO("angle " << a);
            CHECK(p["cd"].get<double>() == Approx(rawCandela(ies, a > 0 ? cRight : cLeft, v)).margin(1e-9));
            ++compared;
        }
        CHECK(compared == 18);
    };
    REQUIRE(g0["sections"].size() == 2);
    checkSection(g0["sections"][0], 0, 180);
    checkSection(g0["sections"][1], 90, 270);
    const Json& g1 = d1["photometry"]["goniometric"];
    CHECK(g1["interpolation"] == "nearest");
    checkSection(g1["sections"][0], 65, 245);
    checkSection(g1["sections"][1], 155, 335);
    // Nearest reads the table differently between entries, so its flux differs (0.07 lm of 9561 for this
    // finely tabulated file: the flux follows the interpolation shown), and the picture with it.
    CHECK(std::abs(g1["integrated_lumens"].get<double>() - g0["integrated_lumens"].get<double>()) > 0.01);
    CHECK(g1["integrated_lumens_bilinear"].get<double>() == Approx(g0["integrated_lumens_bilinear"].get<double>()));
    const Image s0 = readPng(tempPath("gonio_0.png")), s1 = readPng(tempPath("gonio_1.png"));
    const auto& rect = d0["view"]["image_rect"];
    CHECK(changedFraction(s0, s1, rect[0].get<int>(), rect[1].get<int>(), rect[2].get<int>(), rect[3].get<int>(), 2) >
          0.01);

    // The C0–C180 curve is drawn where the dump says: the brightest of the listed points of section 0, in amber.
    REQUIRE(d0["photometry"]["polar_origin"].is_array());
    const double ox = d0["photometry"]["polar_origin"][0].get<double>(),
                 oy = d0["photometry"]["polar_origin"][1].get<double>();
    const double peak = std::max(g0["sections"][0]["max_cd"].get<double>(), g0["sections"][1]["max_cd"].get<double>());
    const double k = d0["photometry"]["polar_radius_px"].get<double>() / peak;
    int drawn = 0, tested = 0;
    for (const auto& p : g0["sections"][0]["points"]) {
        const double I = p["cd"].get<double>(), a = p["angle_deg"].get<double>() * 3.14159265358979 / 180;
        if (I < 0.3 * peak) continue;  // near the centre the two curves and the grid crowd each other
        ++tested;
        drawn += pixelNear(s0, ox + I * std::sin(a) * k, oy + I * std::cos(a) * k, 2,
                           [](const std::uint8_t* c) { return c[0] > 200 && c[1] > 140 && c[2] < 120; });
    }
    CHECK(tested >= 4);
    CHECK(drawn == tested);

    // The solid around the light in the 3D view: while the tab is open and the box is ticked.
    CHECK(d0["photometry"]["solid_in_view"] == true);
    CHECK(d0["photometry"]["solid_lines_in_view"].get<int>() > 100);
    CHECK(d2["photometry"]["solid_lines_in_view"] == 0);
    CHECK(d3["photometry"]["tab_open"] == false);
    CHECK(d3["photometry"]["solid_lines_in_view"] == 0);
    CHECK(d0["missing_translations"].empty());
    CHECK(de["missing_translations"].empty());
}

TEST_CASE(
    "the pinned pixel's area-light samples are core's, drawn on the lights, with shade's closed form next to the "
    "estimate",
    "[lab][xvfb][photometry]") {
    const std::vector<std::pair<std::string, std::string>> variants = {
        {"stratified-4", "stratified"}, {"uniform-4", "uniform"}, {"solid-angle-4", "solid-angle"}};
    const int px = 400, py = 450;
    std::vector<Json> script = {act("set_preset", {{"name", "area-shapes"}})};
    for (const auto& [variant, estimator] : variants) {
        script.push_back(act("set_variant", {{"name", variant}}));
        script.push_back(act("pin", {{"x", px}, {"y", py}}));
        script.push_back(act("select_light", {{"light", "rectangle"}}));
        script.push_back(act("wait_frames", {{"n", 2}}));
        script.push_back(act("dump_state", {{"file", tempPath("area_" + variant + ".json")}}));
        script.push_back(act("screenshot", {{"file", tempPath("area_" + variant + ".png")}}));
    }
    // The editor's shape switch: the rectangle becomes a hexagon of the same area, then half its size.
    script.push_back(act("set_variant", {{"name", "stratified-4"}}));
    script.push_back(act("select_light", {{"light", "rectangle"}}));
    script.push_back(act("photometry", {{"area_shape", "polygon"}, {"area_scale", 0.5}}));
    script.push_back(act("pin", {{"x", px}, {"y", py}}));
    script.push_back(act("save_scene", {{"path", tempPath("area_polygon.json")}}));
    script.push_back(act("dump_state", {{"file", tempPath("area_polygon_dump.json")}}));
    // Dragging an area light by its marker moves its centre under the mouse; a polygon's vertices follow.
    script.push_back(act("drag_gizmo", {{"light", "hexagon"}, {"to_pixel", Json::array({560, 160})}, {"frames", 8}}));
    script.push_back(act("wait_frames", {{"n", 2}}));
    script.push_back(act("dump_state", {{"file", tempPath("area_dragged.json")}}));
    script.push_back(act("save_scene", {{"path", tempPath("area_dragged_scene.json")}}));
    script.push_back(act("quit"));
    REQUIRE(runScript("area_samples", script) == 0);
    {
        INFO("the rectangle turned into a hexagon");
        const Json saved = readJson(tempPath("area_polygon.json"));
        CHECK(saved["lights"][0]["shape"] == "polygon");
        CHECK(saved["lights"][0]["vertices"].size() == 6);
        REQUIRE(runCli("check " + quote(tempPath("area_polygon.json"))) == 0);  // convex, planar, counter-clockwise
        const std::string shadeFile = tempPath("area_polygon_shade.json");
        REQUIRE(runCli("shade " + quote(tempPath("area_polygon.json")) + " --pixel " + std::to_string(px) + "," +
                           std::to_string(py),
                       shadeFile) == 0);
        const Json shade = readJson(shadeFile), dump = readJson(tempPath("area_polygon_dump.json"));
        const Json& values = dump["pins"][0]["values"];
        for (int c = 0; c < 3; ++c)
            CHECK(values["lights[0].diffuse_sampled"][c].get<double>() ==
                  Approx(shade["lights"][0]["diffuse"][c].get<double>()).epsilon(1e-12));
        CHECK(dump["photometry"]["area_samples"][0]["count"] == 4);
    }
    {
        INFO("the hexagon dragged by its marker");
        const Json before = readJson(tempPath("area_polygon_dump.json")),
                   after = readJson(tempPath("area_dragged.json"));
        REQUIRE(after["lights"][2]["name"] == "hexagon");
        const auto& c = after["lights"][2]["position"];
        CHECK(c != before["lights"][2]["position"]);
        setenv("LIGHTLAB_SCENES", LIGHTLAB_SOURCE_DIR "/scenes", 1);
        const lightlab::Scene scene = lightlab::loadScene(lightlab::presetPath("area-shapes"));
        double sx = 0, sy = 0;
        REQUIRE(scene.camera.projectToPixel({c[0], c[1], c[2]}, scene.width, scene.height, sx, sy));
        CHECK(sx == Approx(560.5).margin(2.5));
        CHECK(sy == Approx(160.5).margin(2.5));
        const Json saved = readJson(tempPath("area_dragged_scene.json"));
        const Json& vertices = saved["lights"][2]["vertices"];
        REQUIRE(vertices.size() == 6);
        for (int k = 0; k < 3; ++k) {
            double mean = 0;
            for (const auto& v : vertices) mean += v[k].get<double>() / 6;
            CHECK(mean == Approx(c[k].get<double>()).margin(1e-9));
        }
    }

    const std::string closedFile = tempPath("area_shade_closed.json");
    REQUIRE(runCli("shade area-shapes --variant closed-form --pixel " + std::to_string(px) + "," + std::to_string(py),
                   closedFile) == 0);
    const Json closed = readJson(closedFile);
    setenv("LIGHTLAB_SCENES", LIGHTLAB_SOURCE_DIR "/scenes", 1);
    const lightlab::Scene base = lightlab::loadScene(lightlab::presetPath("area-shapes"));
    for (const auto& [variant, estimator] : variants) {
        INFO("variant " << variant);
        const Json dump = readJson(tempPath("area_" + variant + ".json"));
        const std::string shadeFile = tempPath("area_shade_" + variant + ".json");
        REQUIRE(runCli("shade area-shapes --variant " + variant + " --pixel " + std::to_string(px) + "," +
                           std::to_string(py),
                       shadeFile) == 0);
        const Json shade = readJson(shadeFile);
        REQUIRE(dump["pins"].size() == 1);
        const Json& values = dump["pins"][0]["values"];
        const Json& areas = dump["photometry"]["area_samples"];
        REQUIRE(areas.size() == 3);
        const lightlab::Scene& scene = *base.findVariant(variant)->scene;
        const lightlab::Vec3 x(values["x"][0].get<double>(), values["x"][1].get<double>(),
                               values["x"][2].get<double>());
        int drawnOnLight = 0;
        for (int j = 0; j < 3; ++j) {
            INFO("light " << j);
            const std::string key = "lights[" + std::to_string(j) + "].";
            // The inspector: the closed form is shade's closed-form diffuse, the sampled one shade's estimate.
            for (int c = 0; c < 3; ++c) {
                CHECK(values[key + "diffuse_closed_form"][c].get<double>() ==
                      Approx(closed["lights"][j]["diffuse"][c].get<double>()).epsilon(1e-12));
                CHECK(values[key + "diffuse_sampled"][c].get<double>() ==
                      Approx(shade["lights"][j]["diffuse"][c].get<double>()).epsilon(1e-12));
            }
            CHECK(values[key + "sampled_relative_error"].get<double>() > 0);  // four samples are never exact here
            // The inspector names the estimator in words (the scene file's "solid-angle" is "uniform (solid angle)").
            const std::map<std::string, std::string> words = {
                {"stratified", "stratified"}, {"uniform", "uniform (area)"}, {"solid-angle", "uniform (solid angle)"}};
            REQUIRE(words.count(estimator) == 1);
            CHECK(values[key + "sample_estimator"].get<std::string>().find(words.at(estimator)) != std::string::npos);
            // The samples: exactly core's for this light at the pinned point.
            const Json& a = areas[std::size_t(j)];
            CHECK(a["estimator"] == estimator);
            const auto& light = std::get<lightlab::AreaLight>(scene.lights[std::size_t(j)].source);
            const auto expected = lightlab::areaLightSamplePoints(light, x);
            REQUIRE(a["points"].size() == expected.size());
            CHECK(a["count"] == 4);
            for (std::size_t k = 0; k < expected.size(); ++k) {
                for (int c = 0; c < 3; ++c)
                    CHECK(a["points"][k]["y"][c].get<double>() == Approx(expected[k].y[c]).margin(1e-12));
                CHECK(a["points"][k]["weight"].get<double>() == Approx(expected[k].weight).epsilon(1e-12));
            }
            CHECK(a["diffuse_closed_form"] == values[key + "diffuse_closed_form"]);
        }
        // The red rectangle's samples that add light are drawn as red dots where the dump says.
        for (const auto& p : areas[0]["points"]) {
            if (p["status"] != "emits" || !p["screen"].is_array()) continue;
            const Image shot = readPng(tempPath("area_" + variant + ".png"));
            drawnOnLight += pixelNear(shot, p["screen"][0].get<double>(), p["screen"][1].get<double>(), 1,
                                      [](const std::uint8_t* c) { return c[0] > 200 && c[0] > c[1] + 60; });
        }
        CHECK(drawnOnLight >= 3);
        CHECK(dump["photometry"]["sample_points_in_view"].get<int>() == 12);
    }
}
