// The fast path against the explained double path: every preset, randomised scenes, every SIMD
// instruction set this machine has, every term image. Exact variants must agree to ≤ 1 level of
// 8-bit output away from spot cone edges (and to float accuracy before the display step).
#include <catch2/catch.hpp>

#include <cstdlib>

#include "agreement.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "random_scenes.hpp"

using namespace lightlab;
using namespace lightlab::fast;
using namespace lightlab::fast::testing;

namespace {

/// Linear agreement expected of an exact variant: float rounding of the sums and the powers
/// (exponents up to a few hundred): relative 2e-4 of (1 + |value|).
constexpr double kExactRelativeTolerance = 2e-4;

void requireExactAgreement(const Scene& scene, const Renders& r, const std::string& what) {
    const Agreement a = compare(scene, r.hits, r.reference, r.fast);
    INFO("scene: " << sceneToJson(scene));
    INFO(what << ": " << a.comparedPixels << " pixels compared, " << a.edgePixels << " at a cone edge; worst "
              << a.worst << "; max linear error " << a.maxAbsError);
    CHECK(a.maxLevelDiff <= 1);
    CHECK(a.maxRelativeError <= kExactRelativeTolerance);
}

/// A preset at a size that keeps the reference quick, with the preset's aspect ratio.
void presetSize(const Scene& scene, int& w, int& h) {
    w = 200;
    h = std::max(1, int(200.0 * scene.height / std::max(1, scene.width)));
}

}  // namespace

TEST_CASE("every preset: fast exact agrees with the explained double path on every SIMD target", "[fast][agreement]") {
    const auto presets = listPresets();
    REQUIRE(!presets.empty());
    for (const auto& preset : presets) {
        const Scene scene = loadScene(preset.path);
        int w = 0, h = 0;
        presetSize(scene, w, h);
        const HitBuffer hits = traceHitBuffer(scene, w, h);
        std::vector<Color> reference;
        shadeBufferExplained(scene, hits, Term::Total, reference);
        for (const std::string& target : targetsToTest()) {
            FastOptions options;
            options.simdTarget = target;
            FastRenderer renderer(options);
            renderer.setGeometry(hits);
            Renders r{hits, reference, {}};
            renderer.shadeLinear(scene, Term::Total, r.fast);
            requireExactAgreement(scene, r, preset.name + " on " + target);
        }
    }
}

TEST_CASE("every preset: the ambient, diffuse and specular images agree too", "[fast][agreement][terms]") {
    for (const auto& preset : listPresets()) {
        const Scene scene = loadScene(preset.path);
        for (Term term : {Term::Ambient, Term::Diffuse, Term::Specular}) {
            const Renders r = render(scene, 96, 72, {}, term);
            requireExactAgreement(scene, r, preset.name + ", " + std::string(toString(term)) + " term");
        }
    }
}

TEST_CASE("every preset's variants agree", "[fast][agreement][variants]") {
    for (const auto& preset : listPresets()) {
        const Scene scene = loadScene(preset.path);
        for (const SceneVariant& variant : scene.variants) {
            const Renders r = render(*variant.scene, 96, 72);
            requireExactAgreement(*variant.scene, r, preset.name + ", variant " + variant.name);
        }
    }
}

TEST_CASE("randomised scenes: fast exact agrees with the explained double path on every SIMD target",
          "[fast][agreement][random]") {
    // $LIGHTLAB_FAST_TEST_SCENES and _SEED run more or other scenes (for a longer hunt by hand).
    const char* countEnv = std::getenv("LIGHTLAB_FAST_TEST_SCENES");
    const char* seedEnv = std::getenv("LIGHTLAB_FAST_TEST_SEED");
    SceneDice dice(seedEnv ? unsigned(std::atol(seedEnv)) : 20261214u);
    const int count = countEnv ? std::atoi(countEnv) : 60;
    const auto targets = targetsToTest();
    for (int k = 0; k < count; ++k) {
        const Scene scene = dice.scene();
        const HitBuffer hits = traceHitBuffer(scene, 64, 48);
        std::vector<Color> reference;
        shadeBufferExplained(scene, hits, Term::Total, reference);
        for (const std::string& target : targets) {
            FastOptions options;
            options.simdTarget = target;
            FastRenderer renderer(options);
            renderer.setGeometry(hits);
            Renders r{hits, reference, {}};
            renderer.shadeLinear(scene, Term::Total, r.fast);
            requireExactAgreement(scene, r, "random scene " + std::to_string(k) + " on " + target);
        }
    }
}

TEST_CASE("without a specular term two lights share one division, also where its product leaves float's range",
          "[fast][agreement][paired]") {
    // Lambert pairs the point and spot lights: 1/Xa = Xb / (Xa Xb) with X = d (kc + kl d + kq d²).
    // Two lights 3e6 away with kc = kq = 1 have X ≈ 3e19 each, so Xa Xb ≈ 1e39 is beyond float: such a block
    // must divide twice, or both lights would vanish (1 / ∞ = 0). Each lamp is bright enough to
    // light the sphere about as much as the near ones do. Odd and even counts, a point paired with a spot.
    const std::string lights[] = {
        R"({"type": "point", "position": [2, 1.5, 2], "intensity": [0.6, 0.3, 0.2], "attenuation": [1, 0.2, 0.1]})",
        R"({"type": "point", "position": [-2, 1, 1.5], "intensity": [0.2, 0.6, 0.3], "attenuation": [1, 0.2, 0.1]})",
        R"({"type": "point", "position": [1.8e6, 1.2e6, 2.1e6], "intensity": [5e12, 4e12, 3e12], "attenuation": [1, 0, 1]})",
        R"({"type": "point", "position": [-2.2e6, 0.8e6, 1.9e6], "intensity": [3e12, 5e12, 4e12], "attenuation": [1, 0, 1]})",
        R"({"type": "spot", "position": [0, 3, 2], "axis": [0, -3, -2], "cutoff_deg": 25, "exponent": 8, "intensity": [0.7, 0.7, 0.6]})",
        R"({"type": "spot", "position": [1.7e6, -1.0e6, 2.4e6], "axis": [-1.7, 1.0, -2.4], "cutoff_deg": 60, "exponent": 2,
            "intensity": [4e12, 4e12, 4e12], "attenuation": [1, 0, 1]})"};
    for (int count = 2; count <= 6; ++count) {
        std::string list;
        for (int k = 0; k < count; ++k) list += (k ? ", " : "") + lights[k];
        for (const char* model : {"lambert", "blinn-phong"}) {
            const Scene scene =
                parseScene(std::string(R"({"camera": {"position": [0, 0, 6], "target": [0, 0, 0]}, "model": ")") +
                               model + R"(", "lights": [)" + list + R"(], "objects": [{"shape": "sphere", "material":
                                               {"diffuse": [0.7, 0.55, 0.45], "specular": [0, 0, 0]}}]})",
                           "paired.json");
            for (const std::string& target : targetsToTest()) {
                FastOptions options;
                options.simdTarget = target;
                const Renders r = render(scene, 48, 48, options);
                requireExactAgreement(scene, r, std::to_string(count) + " lights, " + model + ", " + target);
            }
        }
    }
}

TEST_CASE("S1 at full size: ≤ 1 level everywhere but at the spot cone edges", "[fast][agreement][S1]") {
    const Scene s1 = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const Renders r = render(s1, s1.width, s1.height);
    const Agreement a = compare(s1, r.hits, r.reference, r.fast);
    INFO("worst " << a.worst);
    CHECK(a.comparedPixels + a.edgePixels == 823592);  // the benchmark README's figure
    CHECK(a.maxLevelDiff <= 1);
    CHECK(a.maxRelativeError <= kExactRelativeTolerance);
    // The edge band is thin: a few pixels per cone, not a visible part of the image.
    CHECK(a.edgePixels < 200);
}

TEST_CASE("the 8-bit image is the display step of the linear image", "[fast][rgba]") {
    // shadeRgba8 applies the display step in SIMD; it must give core's toRgba8 of shadeLinear.
    SceneDice dice(7);
    for (int k = 0; k < 15; ++k) {
        const Scene scene = dice.scene();
        const HitBuffer hits = traceHitBuffer(scene, 48, 40);
        FastRenderer renderer;
        renderer.setGeometry(hits);
        std::vector<Color> linear;
        std::vector<std::uint8_t> rgba;
        renderer.shadeLinear(scene, Term::Total, linear);
        renderer.shadeRgba8(scene, Term::Total, rgba);
        const std::vector<std::uint8_t> expected = toRgba8(scene, hits, linear, Term::Total);
        REQUIRE(rgba.size() == expected.size());
        int worst = 0;
        for (std::size_t i = 0; i < rgba.size(); ++i)
            worst = std::max(worst, std::abs(int(rgba[i]) - int(expected[i])));
        // float vs double rounding of 255 v + 0.5 can differ by one level exactly at a half.
        CHECK(worst <= 1);
    }
}

TEST_CASE("tiles inside an object are written into the image by the kernel, the same as the others", "[fast][rgba]") {
    // A sphere filling most of a 200×160 image: most 32×32 tiles are whole rows of one object, which the
    // kernel stores into the image itself; the rim's tiles and the partial tiles at the image's right
    // and lower edges (200 and 160 are not multiples of 32) are copied from the worker's buffer.
    // Both ways must give toRgba8 of the linear image, every pixel, background included.
    for (const char* display : {"clamp", "preserve-hue"}) {
        const Scene scene = parseScene(
            std::string(R"({"camera": {"position": [0, 0, 3.2], "target": [0, 0, 0]}, "display": ")") + display +
                R"(", "ambient": [0.1, 0.1, 0.1], "background": [0.2, 0.3, 0.4], "lights": [
            {"type": "point", "position": [1, 1.5, 2], "intensity": [1.6, 1.2, 0.9]},
            {"type": "spot", "position": [-1, 2, 2], "axis": [1, -2, -2], "cutoff_deg": 20, "exponent": 10, "intensity": [2, 2, 2]}],
            "objects": [{"shape": "sphere", "material": {"diffuse": [0.8, 0.6, 0.4], "specular": [0.6, 0.6, 0.6], "shininess": 20}}]})",
            "whole-tiles.json");
        const HitBuffer hits = traceHitBuffer(scene, 200, 160);
        FastRenderer renderer;
        renderer.setGeometry(hits);
        std::vector<Color> linear;
        std::vector<std::uint8_t> rgba;
        renderer.shadeRgba8(scene, Term::Total, rgba);  // first, into an image no earlier frame wrote
        renderer.shadeLinear(scene, Term::Total, linear);
        const std::vector<std::uint8_t> expected = toRgba8(scene, hits, linear, Term::Total);
        REQUIRE(rgba.size() == expected.size());
        int worst = 0;
        for (std::size_t i = 0; i < rgba.size(); ++i)
            worst = std::max(worst, std::abs(int(rgba[i]) - int(expected[i])));
        INFO("display " << display);
        CHECK(worst <= 1);
        // And the image changes with the scene: a second frame with the light moved writes every tile again.
        Scene moved = scene;
        std::get<PointLight>(moved.lights[0].source).position = Point3(-1.5, -1, 2);
        renderer.shadeRgba8(moved, Term::Total, rgba);
        renderer.shadeLinear(moved, Term::Total, linear);
        const std::vector<std::uint8_t> expectedMoved = toRgba8(moved, hits, linear, Term::Total);
        worst = 0;
        for (std::size_t i = 0; i < rgba.size(); ++i)
            worst = std::max(worst, std::abs(int(rgba[i]) - int(expectedMoved[i])));
        CHECK(worst <= 1);
    }
}
