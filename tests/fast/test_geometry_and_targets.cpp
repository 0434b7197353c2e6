// The fast path's view of the hit buffer (only covered pixels, each exactly once, background never
// shaded), its SIMD targets, its options, and its place in core's renderImage.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>

#include "agreement.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/fast/register_fast_shader.hpp"
#include "lightlab/scene_io.hpp"
#include "random_scenes.hpp"

using namespace lightlab;
using namespace lightlab::fast;
using namespace lightlab::fast::testing;

TEST_CASE("the tiles hold every covered pixel exactly once and no background pixel", "[fast][geometry]") {
    SceneDice dice(11);
    for (int k = 0; k < 10; ++k) {
        const Scene scene = dice.scene();
        const HitBuffer hits = traceHitBuffer(scene, 83, 61);  // not a multiple of the tile size
        const FastGeometry g = prepareGeometry(hits, 16);
        CHECK(g.coveredPixels == hits.coveredPixels());
        std::vector<int> seen(hits.pixels.size(), 0);
        for (const Span& span : g.spans) {
            CHECK(span.begin % kMaxLanes == 0);
            CHECK(span.paddedCount % kMaxLanes == 0);
            CHECK(span.paddedCount >= span.count);
            std::uint32_t n = 0;
            for (std::uint32_t r = 0; r < span.runCount; ++r) {
                const PixelRun& run = g.runs[span.firstRun + r];
                for (std::uint32_t t = 0; t < run.length; ++t) {
                    const std::uint32_t index = run.imageIndex + t;
                    const PixelHit& px = hits.pixels[index];
                    REQUIRE(px.hit());
                    CHECK(px.object == span.object);
                    ++seen[index];
                    // The stored position is x − origin, the stored normal n, both rounded to float.
                    const double relative = px.position.x - span.origin.x;
                    CHECK(std::abs(g.x[span.begin + n] - relative) <= 6e-8 * std::abs(relative));
                    CHECK(std::abs(g.nz[span.begin + n] - px.normal.z) < 1e-6);
                    ++n;
                }
            }
            CHECK(n == span.count);
        }
        for (std::size_t i = 0; i < hits.pixels.size(); ++i) CHECK(seen[i] == (hits.pixels[i].hit() ? 1 : 0));
        std::size_t background = 0;
        for (const PixelRun& run : g.backgroundRuns) background += run.length;
        CHECK(background == hits.pixels.size() - hits.coveredPixels());
    }
}

TEST_CASE("whole tiles inside an object are marked, and only they", "[fast][geometry]") {
    // Span::wholeRows lets the kernel write a span into the image row by row: it must hold exactly
    // for the spans that are tileSize rows of tileSize pixels, one image row apart.
    const Scene scene =
        parseScene(R"({"camera": {"position": [0, 0, 3.2], "target": [0, 0, 0]}, "objects": [{"shape": "sphere"}]})",
                   "whole.json");
    const HitBuffer hits = traceHitBuffer(scene, 200, 160);
    for (int tile : {32, 16, 24}) {
        const FastGeometry g = prepareGeometry(hits, tile);
        int whole = 0;
        for (const Span& span : g.spans) {
            bool rows = tile >= kMaxLanes && (tile & (tile - 1)) == 0 && span.runCount == std::uint32_t(tile);
            for (std::uint32_t r = 0; rows && r < span.runCount; ++r) {
                const PixelRun& run = g.runs[span.firstRun + r];
                rows = run.length == std::uint32_t(tile) &&
                       run.imageIndex == g.runs[span.firstRun].imageIndex + r * std::uint32_t(g.width);
            }
            INFO("tile " << tile << ", span at entry " << span.begin);
            CHECK(span.wholeRows == rows);
            whole += span.wholeRows;
        }
        INFO("tile " << tile);
        if (tile == 24)
            CHECK(whole == 0);  // not a power of two: a block could straddle two rows
        else
            CHECK(whole > 5);  // the sphere's inside
    }
}

TEST_CASE("background pixels show the background, and only covered pixels are shaded", "[fast][geometry]") {
    Scene scene = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    scene.background = Color(0.2, 0.4, 0.6);
    const HitBuffer hits = traceHitBuffer(scene, 64, 64);
    FastRenderer renderer;
    renderer.setGeometry(hits);
    std::vector<std::uint8_t> rgba(64 * 64 * 4, 7);
    renderer.shadeRgba8(scene, Term::Total, rgba);
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        if (hits.pixels[i].hit()) continue;
        CHECK(int(rgba[4 * i]) == 51);
        CHECK(int(rgba[4 * i + 1]) == 102);
        CHECK(int(rgba[4 * i + 2]) == 153);
    }
    // Pixel-light work counts only covered pixels: every span holds covered pixels only (above), and
    // the frame shades exactly the spans.
    CHECK(renderer.lastFrame().spans == renderer.geometry().spans.size());
}

TEST_CASE("a covered pixel without a usable normal is an error naming the pixel", "[fast][geometry][errors]") {
    const Scene scene = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    HitBuffer hits = traceHitBuffer(scene, 32, 32);
    hits.pixels[16 * 32 + 16].normal = Vec3(0, 0, 0);
    try {
        prepareGeometry(hits);
        FAIL("no error");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()).find("(16, 16)") != std::string::npos);
        CHECK(std::string(e.what()).find("normal") != std::string::npos);
    }
    hits.pixels[16 * 32 + 16].normal = Vec3(0, 0, 1);
    hits.pixels[3].position = Vec3(std::nan(""), 0, 0);
    hits.pixels[3].object = 0;
    CHECK_THROWS_AS(prepareGeometry(hits), std::invalid_argument);
}

TEST_CASE("the SIMD targets: the portable one is always there, names resolve as caps, nonsense is an error",
          "[fast][targets]") {
    const auto targets = availableSimdTargets();
    REQUIRE(!targets.empty());
    std::set<std::string> names;
    for (const auto& t : targets) {
        names.insert(t.name);
        CHECK(t.floatLanes >= 1);
        CHECK(t.floatLanes <= kMaxLanes);
        CHECK(resolveSimdTarget(t.name).name == t.name);
    }
    CHECK((names.count("emu128") + names.count("scalar")) == 1);
    CHECK(resolveSimdTarget("").name == targets.front().name);  // the widest first
    for (std::size_t i = 1; i < targets.size(); ++i) CHECK(targets[i - 1].floatLanes >= targets[i].floatLanes);
    CHECK_THROWS_AS(resolveSimdTarget("avx1024"), InputError);
    FastOptions bad;
    bad.simdTarget = "avx1024";
    CHECK_THROWS_AS(FastRenderer(bad), InputError);
}

TEST_CASE("variant names round-trip and the environment can choose one", "[fast][options]") {
    for (const std::string& name : variantNames()) {
        const auto a = parseVariant(name);
        REQUIRE(a);
        CHECK(variantName(*a) == name);
    }
    CHECK(!parseVariant("fastest"));
    CHECK(variantName(Approximations{}) == "exact");
    ::setenv("LIGHTLAB_FAST_VARIANT", "schlick", 1);
    CHECK(optionsFromEnvironment().approx.schlickSpecular);
    ::setenv("LIGHTLAB_FAST_VARIANT", "nonsense", 1);
    try {
        optionsFromEnvironment();
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("LIGHTLAB_FAST_VARIANT") != std::string::npos);
        CHECK(std::string(e.what()).find("nonsense") != std::string::npos);
    }
    ::unsetenv("LIGHTLAB_FAST_VARIANT");
    CHECK(!optionsFromEnvironment().approx.any());
}

TEST_CASE("registered with core, --impl fast renders what the explained path renders", "[fast][register]") {
    registerFastShader();
    CHECK(hasPixelShader(ShadingImpl::Fast));
    const Scene scene = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(scene, 96, 96);
    const RenderedImage fast = renderImage(scene, hits, Term::Total, ShadingImpl::Fast);
    const RenderedImage reference = renderImage(scene, hits, Term::Total, ShadingImpl::Explained);
    const Agreement a = compare(scene, hits, reference.linear, fast.linear);
    CHECK(a.maxLevelDiff <= 1);
    int worst = 0;
    for (std::size_t i = 0; i < fast.rgba8.size(); ++i)
        worst = std::max(worst, std::abs(int(fast.rgba8[i]) - int(reference.rgba8[i])));
    CHECK(worst <= 1 + 255 * (a.edgePixels > 0));  // edge pixels may differ by the whole spot term
}

TEST_CASE("one renderer, many frames: lights move, options change, the image follows", "[fast][renderer]") {
    Scene scene = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(scene, 64, 64);
    FastRenderer renderer;
    renderer.setGeometry(hits);
    for (int frame = 0; frame < 5; ++frame) {
        std::get<PointLight>(scene.lights[1].source).position.x += 0.5;
        scene.objects[0].material.shininess = 8 + 10 * frame;
        if (frame == 3) {
            FastOptions o;
            o.threads = 1;
            renderer.setOptions(o);
        }
        std::vector<Color> fast, reference;
        renderer.shadeLinear(scene, Term::Total, fast);
        shadeBufferExplained(scene, hits, Term::Total, reference);
        INFO("frame " << frame);
        CHECK(compare(scene, hits, reference, fast).maxLevelDiff <= 1);
    }
    CHECK(renderer.lastFrame().threads == 1);
}
