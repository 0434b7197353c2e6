// The shading plan: each decision it takes for the scenes where it applies, and each skip exact
// (the image with the skip equals the image of the general plan, which computes everything).
#include <catch2/catch.hpp>

#include "agreement.hpp"
#include "lightlab/fast/shading_plan.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "random_scenes.hpp"

using namespace lightlab;
using namespace lightlab::fast;
using namespace lightlab::fast::testing;

namespace {

Scene s1() { return loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json"); }

/// Largest per-channel difference between the planned and the general (no-skips) fast image.
double planVsGeneral(const Scene& scene, int w, int h, FastOptions planned = {}) {
    const HitBuffer hits = traceHitBuffer(scene, w, h);
    FastOptions general = planned;
    general.planSkips = false;
    FastRenderer a(planned), b(general);
    a.setGeometry(hits);
    b.setGeometry(hits);
    std::vector<Color> ca, cb;
    a.shadeLinear(scene, Term::Total, ca);
    b.shadeLinear(scene, Term::Total, cb);
    double worst = 0;
    for (std::size_t i = 0; i < ca.size(); ++i)
        if (hits.pixels[i].hit() && !nearSpotConeEdge(scene, hits.pixels[i]))
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(ca[i][c] - cb[i][c]) / (1 + std::abs(cb[i][c])));
    return worst;
}

}  // namespace

TEST_CASE("S1's plan: integer power by squaring, one directional, four point, two spot lights, culling on",
          "[fast][plan]") {
    const Scene scene = s1();
    const ShadingPlan plan = makeShadingPlan(scene, Term::Total, {});
    CHECK(plan.ambient);
    CHECK(plan.anySpecular);
    CHECK(!plan.viewerAtInfinity);
    CHECK(plan.cullTiles);
    CHECK(plan.materials.at(0).specular);
    CHECK(plan.materials.at(0).specularPower.method == PowerMethod::Integer);
    CHECK(plan.count(LightPath::Directional) == 1);  // local viewer: e per pixel, so no constant h
    CHECK(plan.count(LightPath::Point) == 4);
    CHECK(plan.count(LightPath::Spot) == 2);
    for (const LightPlan& l : plan.lights)
        if (l.path == LightPath::Spot) CHECK(l.spotPower.method == PowerMethod::Integer);
    CHECK(!plan.describe(scene).empty());
}

TEST_CASE("r_s = 0 or the Lambert model: no specular term", "[fast][plan]") {
    Scene matte = s1();
    matte.objects[0].material.specular = Color(0, 0, 0);
    CHECK(!makeShadingPlan(matte, Term::Total, {}).materials[0].specular);
    Scene lambert = s1();
    lambert.model = LightingModel::Lambert;
    CHECK(!makeShadingPlan(lambert, Term::Total, {}).materials[0].specular);
    CHECK(!makeShadingPlan(s1(), Term::Diffuse, {}).anySpecular);  // the diffuse image has none either
    CHECK(planVsGeneral(matte, 96, 96) <= 1e-5);
    CHECK(planVsGeneral(lambert, 96, 96) <= 1e-5);
}

TEST_CASE("I_a = 0: no ambient term", "[fast][plan]") {
    Scene dark = s1();
    dark.ambient = Color(0, 0, 0);
    CHECK(!makeShadingPlan(dark, Term::Total, {}).ambient);
    CHECK(makeShadingPlan(s1(), Term::Total, {}).ambient);
    CHECK(!makeShadingPlan(s1(), Term::Specular, {}).ambient);
    CHECK(planVsGeneral(dark, 96, 96) <= 1e-5);
}

TEST_CASE("light and eye at infinity: h once per frame, while a local viewer keeps e per pixel", "[fast][plan]") {
    const Scene directional = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1-directional.json");
    const ShadingPlan plan = makeShadingPlan(directional, Term::Total, {});
    CHECK(plan.viewerAtInfinity);
    CHECK(plan.count(LightPath::DirectionalConstH) == 7);
    for (const LightPlan& l : plan.lights) {
        const auto& d = std::get<DirectionalLight>(directional.lights[std::size_t(l.lightIndex)].source);
        CHECK(glm::length(l.constantH - glm::normalize(d.direction + directional.camera.backward())) < 1e-12);
    }
    Scene local = directional;
    local.camera.viewer = ViewerMode::Local;
    CHECK(makeShadingPlan(local, Term::Total, {}).count(LightPath::DirectionalConstH) == 0);
    CHECK(planVsGeneral(directional, 96, 96) <= 1e-5);
}

TEST_CASE("no cone test without spots, and point lights skip the attenuation they do not have", "[fast][plan]") {
    Scene points = s1();
    for (Light& l : points.lights)
        if (auto* s = std::get_if<SpotLight>(&l.source))
            l.source = PointLight{s->position, s->intensity, s->attenuation};
    const ShadingPlan plan = makeShadingPlan(points, Term::Total, {});
    CHECK(plan.count(LightPath::Spot) == 0);
    CHECK(plan.count(LightPath::Point) == 6);
    Scene unattenuated = points;
    for (Light& l : unattenuated.lights)
        if (auto* p = std::get_if<PointLight>(&l.source)) p->attenuation = Attenuation{};
    for (const LightPlan& l : makeShadingPlan(unattenuated, Term::Total, {}).lights)
        if (l.path == LightPath::Point) CHECK(!l.attenuated);
    CHECK(planVsGeneral(points, 96, 96) <= 1e-5);
    CHECK(planVsGeneral(unattenuated, 96, 96) <= 1e-5);
}

TEST_CASE("fractional exponents use exp/log, integer ones repeated squaring, 0 is the constant 1", "[fast][plan]") {
    Scene scene = s1();
    for (double q : {0.0, 1.0, 32.0, 32.5}) {
        scene.objects[0].material.shininess = q;
        const PowerPlan p = makeShadingPlan(scene, Term::Total, {}).materials[0].specularPower;
        CHECK(p.method == (q == 0 ? PowerMethod::One : q == 32.5 ? PowerMethod::General : PowerMethod::Integer));
        CHECK(planVsGeneral(scene, 64, 64) <= 1e-5);
    }
}

TEST_CASE(
    "switched-off and black lights are skipped, while goniometric, area and hair-thin spot lights go to core's scalar "
    "code",
    "[fast][plan]") {
    Scene scene = s1();
    scene.lights[1].enabled = false;
    std::get<PointLight>(scene.lights[2].source).intensity = Color(0, 0, 0);
    std::get<SpotLight>(scene.lights[5].source).cutoffDeg = 0.5;
    const ShadingPlan plan = makeShadingPlan(scene, Term::Total, {});
    CHECK(plan.lights[1].path == LightPath::Skipped);
    CHECK(plan.lights[2].path == LightPath::Skipped);
    CHECK(plan.lights[5].path == LightPath::Scalar);
    for (const auto& preset : listPresets()) {
        const Scene p = loadScene(preset.path);
        const ShadingPlan pp = makeShadingPlan(p, Term::Total, {});
        for (const LightPlan& l : pp.lights) {
            const Light& light = p.lights[std::size_t(l.lightIndex)];
            if (std::holds_alternative<GoniometricLight>(light.source) ||
                std::holds_alternative<AreaLight>(light.source))
                CHECK((l.path == LightPath::Scalar || l.path == LightPath::Skipped));
        }
    }
    const Renders r = render(scene, 128, 128);
    CHECK(compare(scene, r.hits, r.reference, r.fast).maxLevelDiff <= 1);
}

TEST_CASE("exponents beyond float's reach are shaded by core's scalar code, and agree", "[fast][plan]") {
    Scene scene = s1();
    scene.objects[0].material.shininess = 100000;
    std::get<SpotLight>(scene.lights[6].source).exponent = 50000;
    const ShadingPlan plan = makeShadingPlan(scene, Term::Total, {});
    CHECK(plan.materials[0].scalarOnly);
    CHECK(plan.lights[6].path == LightPath::Scalar);
    const Renders r = render(scene, 64, 64);
    CHECK(compare(scene, r.hits, r.reference, r.fast).maxLevelDiff <= 1);
}

TEST_CASE("tile culling skips lights on S1 and changes nothing", "[fast][plan][culling]") {
    const Scene scene = s1();
    const HitBuffer hits = traceHitBuffer(scene, 256, 256);
    FastOptions noCulling;
    noCulling.cullTiles = false;
    FastRenderer culled, full(noCulling);
    culled.setGeometry(hits);
    full.setGeometry(hits);
    std::vector<Color> a, b;
    culled.shadeLinear(scene, Term::Total, a);
    full.shadeLinear(scene, Term::Total, b);
    // The spots' 30° cones and the light behind the sphere miss many tiles.
    CHECK(culled.lastFrame().lightSpansCulled > culled.lastFrame().lightSpansShaded / 4);
    CHECK(full.lastFrame().lightSpansCulled == 0);
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
    // A culled light delivers exactly nothing in the reference; without culling float may add a
    // rounding-sized amount where n·l is within an ulp of 0.
    CHECK(worst <= 1e-6);
}

TEST_CASE("culling on random scenes never drops a light that reaches a pixel", "[fast][plan][culling]") {
    SceneDice dice(4242);
    for (int k = 0; k < 40; ++k) {
        const Scene scene = dice.scene();
        const Renders r = render(scene, 64, 48);  // culling on (the default)
        const Agreement a = compare(scene, r.hits, r.reference, r.fast);
        INFO("random scene " << k);
        CHECK(a.maxLevelDiff <= 1);
    }
}

TEST_CASE("the term images use the plan too: ambient only, diffuse without specular, specular without diffuse",
          "[fast][plan][terms]") {
    const Scene scene = s1();
    for (Term term : {Term::Ambient, Term::Diffuse, Term::Specular}) {
        const Renders r = render(scene, 128, 128, {}, term);
        INFO(toString(term));
        CHECK(compare(scene, r.hits, r.reference, r.fast).maxLevelDiff <= 1);
    }
    CHECK(makeShadingPlan(scene, Term::Ambient, {}).count(LightPath::Skipped) == int(scene.lights.size()));
}
