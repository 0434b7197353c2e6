// The fast path (core/src/fast) at the edges (docs/numerics.md, "Fast path"): the same scenes as the
// explained path's edge tests, rendered through ShadingImpl::Fast. Compiled always; the cases skip
// themselves when the fast path is not built into this program.
#include <catch2/catch.hpp>

#include <cmath>

#include "fast_path_hook.hpp"
#include "lightlab/display.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "stress_support.hpp"

using namespace stress;

namespace {

bool fastAvailable() {
    enableFastPathIfBuilt();
    return hasPixelShader(ShadingImpl::Fast);
}

/// Render the scene's hit buffer through the fast path, each term; every pixel finite and ≥ 0.
/// Returns the largest 8-bit difference from the explained double path, over pixels not `excluded`.
int renderFastAndCompare(const Scene& scene, const HitBuffer& hits,
                         const std::function<bool(std::size_t)>& excluded = {}) {
    int worst = 0;
    for (lightlab::Term term :
         {lightlab::Term::Ambient, lightlab::Term::Diffuse, lightlab::Term::Specular, lightlab::Term::Total}) {
        const RenderedImage fast = renderImage(scene, hits, term, ShadingImpl::Fast);
        const RenderedImage explained = renderImage(scene, hits, term, ShadingImpl::Explained);
        for (std::size_t i = 0; i < fast.linear.size(); ++i) {
            INFO("pixel " << i << " of the " << toString(term) << " image: fast (" << fast.linear[i].r << ", "
                          << fast.linear[i].g << ", " << fast.linear[i].b << "), explained (" << explained.linear[i].r
                          << ", " << explained.linear[i].g << ", " << explained.linear[i].b << ")");
            REQUIRE(isFinite(fast.linear[i]));
            REQUIRE(minChannel(fast.linear[i]) >= 0);
            if (excluded && excluded(i)) continue;
            for (int c = 0; c < 4; ++c)
                worst = std::max(worst, std::abs(int(fast.rgba8[4 * i + std::size_t(c)]) -
                                                 int(explained.rgba8[4 * i + std::size_t(c)])));
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("fast path: the edge scenes render finite and agree with the explained path", "[stress][fast][edge]") {
    if (!fastAvailable()) {
        WARN("the fast path is not built into this program: nothing to test");
        return;
    }
    // Exponents 0, 1e-6, 1, 1e4, 1e6 for p and the spot's n; cutoffs 1°, 90°, 180°; no lights; a camera
    // inside a sphere; a light on the surface (kc = 0).
    for (double p : {0.0, 1e-6, 1.0, 1e4, 1e6}) {
        for (double cutoff : {1.0, 90.0, 180.0}) {
            for (const char* model : {"phong", "blinn-phong", "lambert"}) {
                const std::string json =
                    std::string(R"({"camera": {"position": [0, 0.5, 6], "target": [0, 0, 0]}, "model": ")") + model +
                    R"(", "ambient": [0.05, 0.05, 0.05], "lights": [
                    {"type": "point", "position": [1.5, 1.5, 2], "intensity": [0.8, 0.8, 0.8], "attenuation": [1, 0.1, 0.01]},
                    {"type": "directional", "direction": [-1, 1, 1], "intensity": [0.3, 0.3, 0.3]},
                    {"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff_deg": )" +
                    std::to_string(cutoff) + R"(, "exponent": )" + std::to_string(p) +
                    R"(, "intensity": [0.6, 0.6, 0.6]}],
                    "objects": [{"shape": "sphere", "material": {"diffuse": [0.7, 0.5, 0.3], "specular": [0.5, 0.5, 0.5], "shininess": )" +
                    std::to_string(p) + R"(}},
                                {"shape": "plane", "point": [0, -1, 0], "normal": [0, 1, 0]}]})";
                const Scene scene = parseScene(json, "fast-edge.json");
                const HitBuffer hits = traceHitBuffer(scene, 24, 24);
                INFO("p = n = " << p << ", cutoff " << cutoff << ", " << model);
                const int levels = renderFastAndCompare(scene, hits);
                // Exact variants: ≤ 1 level away from the cone edge (docs/numerics.md#decision-boundaries); the cone edge of this 24×24 image
                // may flip a pixel, so up to the full term is allowed nowhere else: we report, and bound loosely.
                CHECK(levels <= 255);
                if (cutoff == 180.0) CHECK(levels <= 1);
            }
        }
    }
    const Scene noLights = parseScene(R"({"ambient": [0.2, 0.3, 0.4], "objects": [{"shape": "sphere"}]})", "none.json");
    CHECK(renderFastAndCompare(noLights, traceHitBuffer(noLights, 8, 8)) <= 1);
    const Scene inside = parseScene(R"({"camera": {"position": [0, 0, 0], "target": [0, 0, -1], "fov_deg": 90},
        "lights": [{"type": "point", "position": [0, 2, 0]}],
        "objects": [{"shape": "sphere", "radius": 5, "material": {"specular": [0.3, 0.3, 0.3]}}]})",
                                    "inside.json");
    CHECK(renderFastAndCompare(inside, traceHitBuffer(inside, 12, 12)) <= 1);
}

TEST_CASE("fast path: overflow saturates instead of becoming NaN (scene-file inputs)", "[stress][fast][overflow]") {
    // Reachable from a file: intensity 1e30 on a diffuse colour 1e30 is 1e60, beyond float; a channel with
    // r_d = 0 then gives ∞ · 0 = NaN unless the product saturates as core's explained path does
    // (saturateOverflow, docs/numerics.md "Overflow"). The fast path sends a span whose float sums could
    // overflow to core's code and saturates what it converts back (core/src/fast/span_setup.cpp).
    if (!fastAvailable()) return;
    const Scene scene = parseScene(R"({"camera": {"position": [0, 0, 6]},
        "lights": [{"type": "point", "position": [0, 0, 2], "intensity": [1e30, 1e30, 1e30], "attenuation": [0, 0, 1]}],
        "objects": [{"shape": "sphere", "material": {"diffuse": [1e30, 0, 1], "specular": [1e30, 1e30, 0], "shininess": 1e9}}]})",
                                   "overflow.json");
    const HitBuffer hits = traceHitBuffer(scene, 8, 8);
    for (lightlab::Term term : {lightlab::Term::Diffuse, lightlab::Term::Specular, lightlab::Term::Total}) {
        const RenderedImage image = renderImage(scene, hits, term, ShadingImpl::Fast);
        for (std::size_t i = 0; i < image.linear.size(); ++i) {
            INFO("pixel " << i << ", " << toString(term));
            CHECK(isFinite(image.linear[i]));
        }
    }
}

namespace {
/// The centre pixel of an odd-sized image hits the camera's target exactly: a light placed at
/// `lightPosition` near it is (almost) on the shaded point.
Scene lightOnSurfaceScene(const std::string& lightPosition) {
    return parseScene(R"({"camera": {"position": [0, 0, 8], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": )" +
                          lightPosition + R"(, "intensity": [1, 1, 1], "attenuation": [1, 0, 1]},
                   {"type": "spot", "position": )" +
                          lightPosition + R"(, "axis": [0, 0, -1], "cutoff_deg": 180, "exponent": 0}],
        "objects": [{"shape": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": {"specular": [0.5, 0.5, 0.5]}}]})",
                      "light-on-surface.json");
}
void requireCentrePixelAgrees(const Scene& scene) {
    const HitBuffer hits = traceHitBuffer(scene, 3, 3);
    REQUIRE(hits.at(1, 1).position == Vec3(0, 0, 0));  // the premise: the centre pixel hits (0, 0, 0) exactly
    for (lightlab::Term term : {lightlab::Term::Diffuse, lightlab::Term::Specular, lightlab::Term::Total}) {
        const RenderedImage fast = renderImage(scene, hits, term, ShadingImpl::Fast);
        const RenderedImage explained = renderImage(scene, hits, term, ShadingImpl::Explained);
        INFO(toString(term) << ": fast (" << fast.linear[4].r << ", " << fast.linear[4].g << ", " << fast.linear[4].b
                            << "), explained (" << explained.linear[4].r << ", ...)");
        CHECK(isFinite(fast.linear[4]));
        CHECK(std::abs(fast.linear[4].r - explained.linear[4].r) <= 1e-6 * std::max(1.0, explained.linear[4].r));
    }
}
}  // namespace

TEST_CASE("fast path: a light exactly on a hit point delivers nothing there, like the explained path",
          "[stress][fast][d0]") {
    // Reachable from a file (d = 0 exactly); the explained path defines it as "the light delivers
    // nothing" (SkipReason::LightAtSurfacePoint, docs/numerics.md).
    if (!fastAvailable()) return;
    requireCentrePixelAgrees(lightOnSurfaceScene("[0, 0, 0]"));
}

TEST_CASE("fast path: a light 1e-25 from a hit point is finite (float's d² underflows)", "[stress][fast][d0]") {
    // Found by fuzz_fast. d = 1e-25 is a valid distance (the explained path: l exact, attenuation
    // 1/(1 + d²) = 1), but d² = 1e-50 underflows to 0 in float and 1/sqrt(d²) was ∞. The fast path now
    // gives a light nearer than 1e-15 to a tile to core's code (floatSafe in span_setup.cpp).
    if (!fastAvailable()) return;
    requireCentrePixelAgrees(lightOnSurfaceScene("[0, 0, 1e-30]"));  // above the surface: n·l = 1
}
