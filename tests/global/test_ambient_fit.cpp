// The least-squares ambient intensity (E41).
#include <catch2/catch.hpp>

#include "../unit/test_helpers.hpp"
#include "lightlab/global/ambient_fit.hpp"
#include "lightlab/render.hpp"

using namespace lightlab;

namespace {
Scene twoBalls() {
    Scene scene;
    scene.width = scene.height = 32;
    Material a, b;
    a.diffuse = {0.9, 0.5, 0.2};
    b.diffuse = {0.3, 0.6, 0.7};
    scene.objects.push_back({"a", Sphere{{-0.8, 0, 0}, 0.7}, a});
    scene.objects.push_back({"b", Sphere{{0.8, 0, 0}, 0.7}, b});
    scene.lights.push_back(testing_helpers::pointLight("bulb", {2, 3, 4}, {1, 1, 1}));
    return scene;
}
}  // namespace

TEST_CASE("ambient fit: an image made with a known ambient gives that ambient back, with no error left") {
    Scene scene = twoBalls();
    Scene withAmbient = scene;
    withAmbient.ambient = {0.2, 0.3, 0.4};
    const RenderedImage target =
        renderImage(withAmbient, traceHitBuffer(withAmbient, scene.width, scene.height), Term::Total);
    const global::AmbientFit fit = global::fitAmbient(scene, target.linear);
    REQUIRE(fit.pixels > 100);
    CHECK(fit.ambient.r == Approx(0.2).epsilon(1e-12));
    CHECK(fit.ambient.g == Approx(0.3).epsilon(1e-12));
    CHECK(fit.ambient.b == Approx(0.4).epsilon(1e-12));
    CHECK(fit.rmsError < 1e-12);
    CHECK(fit.rmsErrorWithoutAmbient > 0.1);
}

TEST_CASE("ambient fit: one object, a constant offset c: I_a = c / r_d, by hand") {
    // One material: Σ a (g − b) / Σ a² = Σ r_d c / Σ r_d² = c / r_d per channel.
    Scene scene = twoBalls();
    scene.objects.pop_back();
    const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
    RenderedImage image = renderImage(scene, hits, Term::Total);
    for (std::size_t i = 0; i < image.linear.size(); ++i)
        if (hits.pixels[i].hit()) image.linear[i] += Color(0.09, 0.05, 0.02);
    const global::AmbientFit fit = global::fitAmbient(scene, image.linear);
    CHECK(fit.ambient.r == Approx(0.1).epsilon(1e-12));
    CHECK(fit.ambient.g == Approx(0.1).epsilon(1e-12));
    CHECK(fit.ambient.b == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("ambient fit: a global image darker than the local one fits no negative ambient") {
    Scene scene = twoBalls();
    const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
    std::vector<Color> black(hits.pixels.size(), Color{});
    const global::AmbientFit fit = global::fitAmbient(scene, black);
    CHECK(fit.ambient == Color(0, 0, 0));
    CHECK(fit.rmsError == fit.rmsErrorWithoutAmbient);
}

TEST_CASE("ambient fit: an image of the wrong size is an error") {
    REQUIRE_THROWS_WITH(global::fitAmbient(twoBalls(), std::vector<Color>(10)), Catch::Contains("10 pixels"));
}
