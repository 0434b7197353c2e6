// The frame's lights in the kernel's form (span_setup.hpp): listed by LightPath in the kernel's
// order, each carrying what its path needs, and the powers in the kernel's form (E17).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lightlab/fast/shading_plan.hpp"
#include "lightlab/scene_io.hpp"
#include "span_setup.hpp"

using namespace lightlab;
using namespace lightlab::fast;

namespace {

Scene s1() { return loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json"); }

int countIn(const FrameLights& frame, LightPath path) {
    int n = 0;
    for (const FrameLights::Entry& e : frame.lights) n += e.path == path ? 1 : 0;
    return n;
}

}  // namespace

TEST_CASE("the frame's lights are listed by path in the kernel's order, each with what its path needs",
          "[fast][plan]") {
    Scene scene = s1();
    // Spots first in the file, the directional light last: the kernel's order is not the file's.
    std::rotate(scene.lights.begin(), scene.lights.begin() + 5, scene.lights.end());
    std::rotate(scene.lights.begin() + 2, scene.lights.begin() + 3, scene.lights.end());
    REQUIRE(std::holds_alternative<SpotLight>(scene.lights.front().source));
    REQUIRE(std::holds_alternative<DirectionalLight>(scene.lights.back().source));
    const ShadingPlan plan = makeShadingPlan(scene, Term::Total, {});
    FrameLights frame;
    prepareFrameLights(scene, plan, frame);
    REQUIRE(frame.lights.size() == scene.lights.size());  // S1: every light is the kernel's
    for (std::size_t i = 1; i < frame.lights.size(); ++i)
        CHECK(int(frame.lights[i - 1].path) <= int(frame.lights[i].path));
    CHECK(countIn(frame, LightPath::Directional) == 1);
    CHECK(countIn(frame, LightPath::Point) == 4);
    CHECK(countIn(frame, LightPath::Spot) == 2);
    CHECK(frame.scalarLights.empty());
    for (const FrameLights::Entry& e : frame.lights) {
        const Light& light = scene.lights[std::size_t(e.lightIndex)];
        INFO("light " << light.name);
        CHECK(isKernelPath(e.path));
        if (const auto* d = std::get_if<DirectionalLight>(&light.source)) {
            CHECK(isDirectional(e.path));
            for (int c = 0; c < 3; ++c) CHECK(e.kernel.direction[c] == float(d->direction[c]));
        } else if (const auto* s = std::get_if<SpotLight>(&light.source)) {
            CHECK(e.path == LightPath::Spot);
            CHECK(e.cone.has_value());
            CHECK(e.kernel.coneTest == (s->cutoffDeg < 180));
            if (s->cutoffDeg < 180) CHECK(e.kernel.cosCutoff == float(std::cos(s->cutoffDeg * std::numbers::pi / 180)));
        } else {
            CHECK(std::holds_alternative<PointLight>(light.source));
            CHECK(e.path == LightPath::Point);
            CHECK(!e.cone.has_value());
            CHECK(!e.kernel.coneTest);
        }
    }
}

TEST_CASE("the general plan shades a point light as a spot whose cone holds every direction", "[fast][plan]") {
    const Scene scene = s1();
    FastOptions general;
    general.planSkips = false;
    const ShadingPlan plan = makeShadingPlan(scene, Term::Total, general);
    FrameLights frame;
    prepareFrameLights(scene, plan, frame);
    int points = 0;
    for (const FrameLights::Entry& e : frame.lights) {
        if (!std::holds_alternative<PointLight>(scene.lights[std::size_t(e.lightIndex)].source)) continue;
        ++points;
        CHECK(e.path == LightPath::Spot);
        CHECK(e.kernel.coneTest);
        CHECK(e.kernel.cosCutoff < -1.0f);  // below every cos α, even rounded
        CHECK(!e.cone.has_value());         // no cone culling: a point light has no cone
    }
    CHECK(points == 4);
}

TEST_CASE("powers of (n·h)² in the kernel's form: an even q halves, an odd q raises the square root", "[fast][plan]") {
    const kernel::Power even = kernelPower(PowerPlan{PowerMethod::Integer, 32}, true);
    CHECK(even.method == PowerMethod::Integer);
    CHECK(even.n == 16);
    CHECK(!even.sqrtOfBase);
    const kernel::Power odd = kernelPower(PowerPlan{PowerMethod::Integer, 33}, true);
    CHECK(odd.n == 33);
    CHECK(odd.sqrtOfBase);
    const kernel::Power ofCos = kernelPower(PowerPlan{PowerMethod::Integer, 33}, false);
    CHECK(ofCos.n == 33);
    CHECK(!ofCos.sqrtOfBase);
    const kernel::Power general = kernelPower(PowerPlan{PowerMethod::General, 32.5}, true);
    CHECK(general.p == 16.25f);
    CHECK(!general.sqrtOfBase);
    const kernel::Power schlick = kernelPower(PowerPlan{PowerMethod::Schlick, 40}, true);
    CHECK(schlick.schlickN == 40.0f);
    CHECK(schlick.sqrtOfBase);
    CHECK(kernelPower(PowerPlan{PowerMethod::One, 0}, true).method == PowerMethod::One);
}
