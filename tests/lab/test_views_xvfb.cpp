// What the 3D view and the plots draw, checked through the state dump's `views` (docs/lab.md#vector-fields-and-the-side-inset):
// the vector field's grid and vectors, the side inset, the arrow labels, the Phong and Blinn-Phong
// lobes, the spot falloff plot, the goniometric table marks and the comparison's difference stage.
// Expected values are derived here from the scene files and closed forms, not taken from the lab.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lab_process.hpp"
#include "lightlab/scene_io.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {

glm::dvec3 v3(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180 / std::numbers::pi;
}

/// The largest angle between the vectors `key` of any two field points.
double spreadDeg(const Json& points, const char* key) {
    double largest = 0;
    for (std::size_t a = 0; a < points.size(); ++a)
        for (std::size_t b = a + 1; b < points.size(); ++b)
            largest = std::max(largest, angleDeg(v3(points[a][key]), v3(points[b][key])));
    return largest;
}

lightlab::Scene sceneFile(const std::string& file) {
    return lightlab::loadScene(std::string(LIGHTLAB_SOURCE_DIR) + "/scenes/" + file);
}

}  // namespace

TEST_CASE(
    "the vector field shows h constant for a directional light and an infinite viewer, and "
    "converging l and e for a point light and a local viewer",
    "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "point-vs-directional"}}),
        act("views", {{"vector_field", true}, {"field_grid", Json::array({8, 6})}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("field_point.json")}}),
        act("set_variant", {{"name", "directional"}}),
        act("set_viewer", {{"viewer", "infinite"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("field_directional.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("field", script) == 0);
    const Json point = readJson(tempPath("field_point.json"));
    const Json dir = readJson(tempPath("field_directional.json"));
    const Json& fp = point["views"]["vector_field"];
    const Json& fd = dir["views"]["vector_field"];
    REQUIRE(fp["on"] == true);
    CHECK(fp["columns"] == 8);
    CHECK(fp["rows"] == 6);
    REQUIRE(fp["points"].size() >= 12);  // ball and floor fill most of the picture
    REQUIRE(fd["points"].size() >= 12);
    // l and e at every point, h too unless the model is Lambert's (no specular term).
    const int perPoint = point["model"] == "lambert" ? 2 : 3;
    CHECK(fp["arrows_drawn"].get<int>() == perPoint * int(fp["points"].size()));

    // The grid: centres of 8 × 6 equal cells (80 × 80 pixels) of the 640 × 480 scene image.
    for (const auto& p : fp["points"]) {
        const int px = p["pixel"][0], py = p["pixel"][1];
        CHECK((px - 40) % 80 == 0);
        CHECK((py - 40) % 80 == 0);
        CHECK(px <= 600);
        CHECK(py <= 440);
    }
    // Point light, local viewer: l toward the bulb, e toward the camera, h their bisector.
    const glm::dvec3 bulb = v3(point["lights"][0]["position"]);
    const glm::dvec3 eye = v3(point["camera"]["position"]);
    for (const auto& p : fp["points"]) {
        const glm::dvec3 x = v3(p["x"]);
        CHECK(angleDeg(v3(p["l"]), bulb - x) < 1e-6);
        CHECK(angleDeg(v3(p["e"]), eye - x) < 1e-6);
        CHECK(angleDeg(v3(p["h"]), v3(p["l"]) + v3(p["e"])) < 1e-6);
    }
    CHECK(spreadDeg(fp["points"], "l") > 20);
    CHECK(spreadDeg(fp["points"], "e") > 10);
    CHECK(spreadDeg(fp["points"], "h") > 5);

    // Directional light and infinite viewer: l, e and therefore h are the same at every point.
    REQUIRE(dir["viewer"] == "infinite");
    const glm::dvec3 sun = v3(dir["lights"][0]["direction"]);
    for (const auto& p : fd["points"]) CHECK(angleDeg(v3(p["l"]), sun) < 1e-9);
    CHECK(spreadDeg(fd["points"], "e") < 1e-9);
    CHECK(spreadDeg(fd["points"], "h") < 1e-9);
    CHECK(fd["h_spread_deg"].get<double>() < 1e-9);
}

TEST_CASE("in presentation mode at 1024x768 the side inset goes beside a picture too small to hold it",
          "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "infinite-viewer"}}),
        act("presentation", {{"on", true}}),
        act("pin", {{"x", 320}, {"y", 300}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("inset_beside.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("inset_beside", script, "--window 1024x768") == 0);
    const Json st = readJson(tempPath("inset_beside.json"));
    REQUIRE(st["pins"][0]["hit"] == true);
    const Json& inset = st["views"]["inset"];
    const Json& img = st["view"]["image_rect"];  // x, y, w, h
    const double side = std::min(img[2].get<double>(), img[3].get<double>());
    INFO("image " << img.dump() << ", inset " << inset["rect"].dump());
    // 30 % of the picture would be too small for the zoomed labels: the inset is drawn in the margin
    // instead, right of the picture, level with its top, and larger than a corner of it could be.
    REQUIRE(inset["drawn"] == true);
    CHECK(inset["rect"][0].get<double>() >= img[0].get<double>() + img[2].get<double>());
    CHECK(inset["rect"][1].get<double>() == Approx(img[1].get<double>()));
    CHECK(inset["rect"][2].get<double>() - inset["rect"][0].get<double>() > 0.3 * side);
    CHECK(inset["rect"][2].get<double>() <= 1024);
    // And nothing of it over other text or the pin (the lab's own measure).
    CHECK(st["legibility"]["overlapping"].empty());
    CHECK(st["legibility"]["covered_marks"].empty());
    CHECK(st["legibility"]["clipped"].empty());
}

TEST_CASE(
    "the side inset shows e at its length where the 3D view shows a dot, turns on its own, and "
    "the arrow labels sit beside their heads without overlapping",
    "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "phong-vs-blinn-phong"}}),
        act("pin", {{"x", 320}, {"y", 240}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("inset_side.json")}}),
        act("views", {{"inset_orbit", Json::array({0, 0})}, {"arrow_scale", 2.0}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("inset_front.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("inset", script) == 0);
    const Json side = readJson(tempPath("inset_side.json"));
    const Json front = readJson(tempPath("inset_front.json"));
    REQUIRE(side["pins"][0]["hit"] == true);
    const Json& inset = side["views"]["inset"];
    REQUIRE(inset["drawn"] == true);
    // Inside the 3D view's image.
    const Json& img = side["view"]["image_rect"];
    CHECK(inset["rect"][0].get<double>() >= img[0].get<double>());
    CHECK(inset["rect"][2].get<double>() <= img[0].get<double>() + img[2].get<double>());
    // The inset looks at right angles to the camera, so e (nearly the camera's backward axis at the
    // picture's centre) has nearly its full length: |e − (e·d) d| = √(1 − (e·d)²).
    const glm::dvec3 e = v3(side["pins"][0]["values"]["e"]);
    const glm::dvec3 d = v3(inset["forward"]);
    const glm::dvec3 camForward = glm::normalize(v3(side["camera"]["target"]) - v3(side["camera"]["position"]));
    CHECK(std::abs(glm::dot(d, camForward)) < 1e-9);
    const double expected = std::sqrt(1 - glm::dot(e, d) * glm::dot(e, d));
    const double shown = std::hypot(inset["vectors"]["e"][0].get<double>(), inset["vectors"]["e"][1].get<double>());
    CHECK(shown == Approx(expected).margin(1e-9));
    CHECK(shown > 0.9);
    // Turned to the camera's own view, the inset sees e end-on, as the 3D view does.
    const Json& insetFront = front["views"]["inset"];
    CHECK(insetFront["yaw_deg"].get<double>() == 0);
    CHECK(glm::dot(v3(insetFront["forward"]), camForward) == Approx(1).margin(1e-9));
    CHECK(std::hypot(insetFront["vectors"]["e"][0].get<double>(), insetFront["vectors"]["e"][1].get<double>()) < 0.3);

    // Labels: one per arrow (n, e, l, r, h), each near its own head, never over another head, never
    // over another label.
    for (const Json* dump : {&side, &front}) {
        const Json& labels = (*dump)["views"]["pin_labels"];
        REQUIRE(labels.size() == 5);
        for (std::size_t a = 0; a < labels.size(); ++a) {
            const Json& r = labels[a]["rect"];
            const double cx = std::clamp(labels[a]["tip"][0].get<double>(), r[0].get<double>(), r[2].get<double>());
            const double cy = std::clamp(labels[a]["tip"][1].get<double>(), r[1].get<double>(), r[3].get<double>());
            CHECK(std::hypot(cx - labels[a]["tip"][0].get<double>(), cy - labels[a]["tip"][1].get<double>()) < 40);
            for (std::size_t b = 0; b < labels.size(); ++b) {
                if (a == b) continue;
                const Json& s = labels[b]["rect"];
                const bool overlap = r[0] < s[2] && s[0] < r[2] && r[1] < s[3] && s[1] < r[3];
                CHECK_FALSE(overlap);
                const double tx = labels[b]["tip"][0], ty = labels[b]["tip"][1];
                const bool onHead = tx > r[0] && tx < r[2] && ty > r[1] && ty < r[3];
                CHECK_FALSE(onHead);
            }
        }
    }
    CHECK(front["views"]["arrow_scale"].get<double>() == 2.0);
}

TEST_CASE("the cross-section compares the Phong lobe (r·e)^p with the Blinn-Phong lobe (n·h)^q, q = 4p",
          "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "phong-vs-blinn-phong"}}),
        act("pin", {{"x", 450}, {"y", 400}}),  // the floor's highlight, seen at a grazing angle
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("lobes.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("lobes", script) == 0);
    const Json s = readJson(tempPath("lobes.json"));
    const Json& c = s["views"]["lobe_comparison"];
    REQUIRE(c["on"] == true);
    CHECK(c["p"].get<double>() == 16);  // the scene file's Phong exponent
    CHECK(c["q"].get<double>() == 64);
    const Json& values = s["pins"][0]["values"];
    const glm::dvec3 n = v3(values["n"]), l = v3(values["lights[0].l"]), r = 2 * glm::dot(n, l) * n - l;
    REQUIRE(glm::dot(n, l) > 0);
    // Each lobe is k · max(0, cos)^exponent with one k (the light and material, the same for every
    // direction of e): the ratio to the closed form is constant where the lobe is not 0.
    auto ratios = [&](const Json& lobe, bool blinn, double exponent) {
        std::vector<double> out;
        for (const auto& sample : lobe) {
            const glm::dvec3 e = v3(sample["direction"]);
            const double base = blinn ? glm::dot(n, glm::normalize(l + e)) : glm::dot(r, e);
            const double spec = sample["specular"];
            if (base > 0.3 && spec > 1e-9) out.push_back(spec / std::pow(base, exponent));
            if (base <= 0) CHECK(spec == 0);
        }
        return out;
    };
    const auto phong = ratios(c["phong"], false, 16), blinn = ratios(c["blinn_phong"], true, 64);
    REQUIRE(phong.size() >= 2);
    REQUIRE(blinn.size() >= 2);
    for (double k : phong) CHECK(k == Approx(phong[0]).epsilon(1e-9));
    for (double k : blinn) CHECK(k == Approx(blinn[0]).epsilon(1e-9));
    CHECK(phong[0] == Approx(blinn[0]).epsilon(1e-9));  // the same light and material
}

TEST_CASE("the Light tab plots a spot's falloff cos^n α with its cutoff and marks the pin's α", "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "spot-light"}}),
        act("set_variant", {{"name", "n10"}}),
        act("tab", {{"name", "light"}}),
        act("pin", {{"x", 320}, {"y", 300}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("spot.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("spot", script) == 0);
    const Json s = readJson(tempPath("spot.json"));
    const Json& sp = s["views"]["spot_plot"];
    REQUIRE(sp.is_object());
    const double n = 10, cutoff = 25;  // the n10 variant of scenes/06-spot-light.json
    CHECK(sp["exponent"].get<double>() == n);
    CHECK(sp["cutoff_deg"].get<double>() == cutoff);
    for (const auto& sample : sp["samples"]) {
        const double a = sample["alpha_deg"];
        if (std::abs(a - cutoff) < 1e-6) continue;
        const double expected = a < cutoff ? std::pow(std::cos(a * std::numbers::pi / 180), n) : 0.0;
        CHECK(sample["factor"].get<double>() == Approx(expected).margin(1e-12));
    }
    CHECK(sp["alpha_max_deg"].get<double>() > cutoff);
    // The pin's α: the angle between the spot's axis and the direction from the spot to the pinned point.
    const lightlab::Scene scene = sceneFile("06-spot-light.json");
    const auto& spot = std::get<lightlab::SpotLight>(scene.lights[0].source);
    REQUIRE(s["pins"][0]["hit"] == true);
    const glm::dvec3 x = v3(s["pins"][0]["values"]["x"]);
    const double alpha = angleDeg(spot.axis, x - spot.position);
    CHECK(sp["pin_alpha_deg"].get<double>() == Approx(alpha).margin(1e-9));
    const double factor = alpha < cutoff ? std::pow(std::cos(alpha * std::numbers::pi / 180), n) : 0.0;
    CHECK(sp["pin_factor"].get<double>() == Approx(factor).margin(1e-9));
    // Drawn: the cutoff line and the pin's mark at their places on the α axis.
    const Json& drawn = sp["drawn"];
    REQUIRE(drawn["light"] == 0);
    const double x0 = drawn["rect"][0], x1 = drawn["rect"][2], amax = sp["alpha_max_deg"];
    CHECK(drawn["cutoff_x"].get<double>() == Approx(x0 + (x1 - x0) * cutoff / amax).margin(0.5));
    REQUIRE(drawn["pin_marked"] == true);
    CHECK(drawn["pin_x"].get<double>() == Approx(x0 + (x1 - x0) * std::min(alpha, amax) / amax).margin(0.5));
}

TEST_CASE("the polar diagram marks the goniometric table's own directions with the table's values",
          "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "goniometric"}}),
        act("tab", {{"name", "light"}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("marks.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("marks", script) == 0);
    const Json s = readJson(tempPath("marks.json"));
    const Json& tm = s["views"]["table_marks"];
    REQUIRE(tm.is_object());
    const lightlab::Scene scene = sceneFile("07-goniometric.json");
    const auto& table = std::get<lightlab::GoniometricLight>(scene.lights[0].source).table;
    // θ 0…120° in one C-plane (rotationally symmetric): on each section, the entries on the right and,
    // but for θ = 0, mirrored on the left.
    const std::size_t perPlane = 2 * table.thetaDeg.size() - 1;
    REQUIRE(tm["planes"].size() == 2);
    CHECK(tm["drawn"].get<std::size_t>() == 2 * perPlane);
    for (const auto& plane : tm["planes"]) {
        REQUIRE(plane["marks"].size() == perPlane);
        for (const auto& m : plane["marks"]) {
            const double a = std::abs(m["angle_deg"].get<double>());
            const auto it = std::find(table.thetaDeg.begin(), table.thetaDeg.end(), a);
            REQUIRE(it != table.thetaDeg.end());
            CHECK(m["on_table_plane"] == true);
            CHECK(m["intensity"].get<double>() == Approx(table.at(0, std::size_t(it - table.thetaDeg.begin()))));
        }
    }
}

TEST_CASE(
    "clamp against preserve-hue differs after the display step, and the dump says which "
    "difference is shown",
    "[lab][xvfb][views]") {
    const std::vector<Json> script = {
        act("set_preset", {{"name", "clamp-vs-preserve-hue"}}),
        act("main_view", {{"view", "compare"}}),
        act("compare", {{"a", "clamp"}, {"b", "preserve-hue"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("stage_auto.json")}}),
        act("views", {{"difference", "linear"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("stage_linear.json")}}),
        act("set_preset", {{"name", "point-vs-directional"}}),
        act("views", {{"difference", "auto"}}),
        act("compare", {{"a", "point"}, {"b", "directional"}}),
        act("wait_frames", {{"n", 1}}),
        act("dump_state", {{"file", tempPath("stage_other.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("stage", script) == 0);
    const Json a = readJson(tempPath("stage_auto.json"));
    const Json l = readJson(tempPath("stage_linear.json"));
    const Json o = readJson(tempPath("stage_other.json"));
    REQUIRE(a["compare"]["ready"] == true);
    CHECK(a["views"]["difference"]["choice"] == "auto");
    CHECK(a["views"]["difference"]["shown"] == "displayed");
    // The light drives the ball's red channel to about 2: clamping gives (1, g, b), preserve-hue divides
    // all channels by r, so green differs by a visible amount (far above one 8-bit level).
    CHECK(a["views"]["difference"]["max_diff"].get<double>() > 0.1);
    CHECK(l["views"]["difference"]["shown"] == "linear");
    CHECK(l["views"]["difference"]["max_diff"].get<double>() < 1e-4);  // before the display step they agree
    // Variants that differ in more than the display step: the linear difference, as before.
    CHECK(o["views"]["difference"]["shown"] == "linear");
    CHECK(o["compare"]["max_diff"].get<double>() > 0.05);
}

TEST_CASE(
    "presentation mode draws the arrows, their heads, labels, the handles, the pins and the key hints at its zoom",
    "[lab][xvfb][views]") {
    // 1600×900: the zoom is 2 (a display of 850 rows and more, docs/lab.md#presets-and-presentation-mode).
    const std::vector<Json> script = {
        act("set_preset", {{"name", "spot-light"}}),
        act("pin", {{"x", 320}, {"y", 360}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("zoom_normal.json")}}),
        act("presentation", {{"on", true}}),
        act("wait_frames", {{"n", 2}}),
        act("dump_state", {{"file", tempPath("zoom_presentation.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("zoom", script, "--window 1600x900") == 0);
    const Json normal = readJson(tempPath("zoom_normal.json"))["views"]["drawing"];
    const Json shown = readJson(tempPath("zoom_presentation.json"));
    const Json& zoomed = shown["views"]["drawing"];
    INFO(normal.dump() << "\n" << zoomed.dump());
    CHECK(normal["scale"] == 1);
    CHECK(zoomed["scale"] == 2);
    // The normal layout's marks: 2 px arrows with 10 px heads, 7 px markers and rings, 16 px labels.
    CHECK(normal["arrow_width"] == 2);
    CHECK(normal["arrowhead"] == 10);
    CHECK(normal["handle_radius"] == 7);
    CHECK(normal["pin_ring"] == 7);
    CHECK(normal["label_px"].get<double>() == Approx(16));
    CHECK(normal["keys_px"] == 0);  // no key hints outside presentation mode
    for (const char* size : {"arrow_width", "arrowhead", "handle_radius", "pin_ring", "label_px"})
        CHECK(zoomed[size].get<double>() == Approx(2 * normal[size].get<double>()));
    CHECK(zoomed["keys_px"].get<double>() == Approx(32));
    // The key hints are drawn in that type and lie over no other text, the title included.
    bool keys = false;
    for (const auto& t : shown["legibility"]["texts"])
        keys |= t["window"] == "##main" && t["rect"][3].get<double>() > 20 &&
                t["text"].get<std::string>().find("Esc") != std::string::npos;
    CHECK(keys);
    CHECK(shown["legibility"]["overlapping"].empty());
}
