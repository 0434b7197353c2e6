// One pixel in all panels and the keys of the presets, end to end under xvfb-run: with "Follow the
// mouse" on, the step-through, the formula and the cross-section show the hovered pixel (and say so
// in the state dump); Shift+3 through the real key path opens the thirteenth preset.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lab_process.hpp"
#include "lightlab/presets.hpp"

using namespace lab_process;
using Json = nlohmann::json;

namespace {
const Json* stepWithId(const Json& steps, const std::string& id) {
    for (const auto& s : steps["all"])
        if (s["id"] == id) return &s;
    return nullptr;
}

/// r·e as a step writes it (three decimals), from the cross-section's Θ = ∠(r, e) (E12): cos Θ.
std::string reFromTheta(double thetaDeg) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "r·e = %.3f", std::cos(thetaDeg * 3.14159265358979323846 / 180));
    return buf;
}
}  // namespace

TEST_CASE("with Follow the mouse on every panel shows the hovered pixel, and the pin when it is off",
          "[lab][xvfb][pixel]") {
    // shininess-sweep: 1400 × 320, orthographic, 0.01125 units per pixel; the pin on the middle ball
    // (p = 32, centre pixel 700, 160), the mouse on the fourth (p = 128, centre x = 3 → pixel 967).
    const Json pin = Json::array({700, 160});
    const std::vector<Json> script = {
        act("set_preset", {{"name", "shininess-sweep"}}),
        act("pin", {{"x", 700}, {"y", 160}, {"follow_mouse", true}}),
        act("step_to", {{"index", 9}}),
        act("hover", {{"x", 967.5}, {"y", 130.5}}),  // the pixel's centre
        act("dump_state", {{"file", tempPath("pixel_follow.json")}}),
        act("pin", {{"x", 700}, {"y", 160}, {"follow_mouse", false}}),
        act("hover", {{"x", 967.5}, {"y", 130.5}}),
        act("dump_state", {{"file", tempPath("pixel_pinned.json")}}),
        act("quit"),
    };
    REQUIRE(runScript("pixel", script) == 0);
    for (const auto& [file, source] :
         {std::pair{"pixel_follow.json", "hover"}, std::pair{"pixel_pinned.json", "pin"}}) {
        INFO(file);
        const Json dump = readJson(tempPath(file));
        REQUIRE(dump["pins"].size() == 1);
        CHECK(dump["pins"][0]["pixel"] == pin);
        CHECK(dump["inspector"]["source"] == source);
        // The mouse lands on the scene pixel under the screen pixel nearest the centre asked for (the
        // 3D view shows the 1400 × 320 image scaled): within a pixel of it.
        const Json expected = source == std::string("hover") ? dump["inspector"]["pixel"] : pin;
        CHECK(std::abs(expected[0].get<int>() - (source == std::string("hover") ? 967 : 700)) <= 1);
        CHECK(std::abs(expected[1].get<int>() - (source == std::string("hover") ? 130 : 160)) <= 1);
        CHECK(dump["inspector"]["pixel"] == expected);
        CHECK(dump["steps"]["pixel"] == expected);
        CHECK(dump["formula"]["pixel"] == expected);
        CHECK(dump["cross_section"]["pixel"] == expected);
        // The step-through's numbers are the cross-section's: its r·e is cos Θ of the plot.
        const Json* power = stepWithId(dump["steps"], "specular_power");
        REQUIRE(power);
        const std::string re = reFromTheta(dump["cross_section"]["theta_deg"].get<double>());
        INFO((*power)["sentence"].get<std::string>() << " / " << re);
        CHECK((*power)["sentence"].get<std::string>().find(re) != std::string::npos);
        // The formula's exponent is the hovered (or pinned) ball's.
        CHECK(dump["formula"]["text"].get<std::string>().find(source == std::string("hover") ? "^128" : "^32") !=
              std::string::npos);
    }
}

TEST_CASE("Shift+3 pressed and released within one frame opens the thirteenth preset", "[lab][xvfb][keys]") {
    const auto presets = lightlab::listPresets();
    REQUIRE(presets.size() >= 13);
    // The script's key action sends Shift down, 3 down, 3 up, Shift up in one frame.
    REQUIRE(runScript("shift3",
                      {act("set_preset", {{"name", presets[0].name}}), act("key", {{"key", "3"}, {"shift", true}}),
                       act("wait_frames", {{"n", 1}}), act("dump_state", {{"file", tempPath("shift3.json")}}),
                       act("key", {{"key", "3"}}), act("wait_frames", {{"n", 1}}),
                       act("dump_state", {{"file", tempPath("plain3.json")}}), act("quit")}) == 0);
    CHECK(readJson(tempPath("shift3.json"))["preset"] == presets[12].name);
    CHECK(readJson(tempPath("plain3.json"))["preset"] == presets[2].name);
}
