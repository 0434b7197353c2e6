#pragma once
// How the fast path is judged: against core's explained path in double (the accuracy reference),
// pixel by pixel, in 8-bit levels after the display step and in linear values before it.
// Pixels within 1e-6 (in cos α) of a spot's cone edge are counted apart: there the model has a hard
// step that float cannot place (bench/README.md), so the whole spot term may differ.
// This file is the tests' own: it shares no code with the fast path or the benchmark.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "lightlab/display.hpp"
#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/lights/spot_light.hpp"
#include "lightlab/render.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::fast::testing {

/// Whether some spot's cone edge passes within 1e-6 (in cos α) of the pixel's point.
inline bool nearSpotConeEdge(const Scene& scene, const PixelHit& px) {
    for (const Light& light : scene.lights) {
        const auto* spot = std::get_if<SpotLight>(&light.source);
        if (!spot || !light.enabled || spot->cutoffDeg >= 180) continue;
        const Vec3 toLight = spot->position - px.position;
        const double len = glm::length(toLight);
        if (!(len > 0)) continue;
        const Vec3 axis = glm::normalize(spot->axis);
        const double cosAlpha = glm::dot(axis, -toLight / len);
        if (std::abs(cosAlpha - std::cos(spot->cutoffDeg * std::numbers::pi / 180.0)) < 1e-6) return true;
    }
    return false;
}

struct Agreement {
    int maxLevelDiff = 0;         ///< over pixels away from a cone edge
    double maxAbsError = 0;       ///< linear, over pixels away from a cone edge
    double maxRelativeError = 0;  ///< |Δ| / (1 + |reference|), same pixels
    std::size_t edgePixels = 0;
    std::size_t comparedPixels = 0;
    std::string worst;  ///< where the largest level difference is, for failure messages
};

/// Compare linear colours (fast vs reference) of the covered pixels, and their 8-bit images.
inline Agreement compare(const Scene& scene, const HitBuffer& hits, const std::vector<Color>& reference,
                         const std::vector<Color>& fast) {
    Agreement a;
    for (int y = 0; y < hits.height; ++y) {
        for (int x = 0; x < hits.width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(hits.width) + std::size_t(x);
            const PixelHit& px = hits.pixels[i];
            if (!px.hit()) continue;
            if (nearSpotConeEdge(scene, px)) {
                ++a.edgePixels;
                continue;
            }
            ++a.comparedPixels;
            const Color shownRef = applyDisplay(scene.display, reference[i]);
            const Color shownFast = applyDisplay(scene.display, fast[i]);
            for (int c = 0; c < 3; ++c) {
                const int levels = std::abs(int(toLevel8(shownRef[c])) - int(toLevel8(shownFast[c])));
                const double err = std::abs(reference[i][c] - fast[i][c]);
                if (!(err <= a.maxAbsError)) a.maxAbsError = err;  // NaN propagates as "worse"
                a.maxRelativeError = std::max(a.maxRelativeError, err / (1 + std::abs(reference[i][c])));
                if (std::isnan(err)) a.maxRelativeError = err;
                if (levels > a.maxLevelDiff) {
                    a.maxLevelDiff = levels;
                    std::ostringstream os;
                    os << "pixel (" << x << ", " << y << ") channel " << c << ": reference " << reference[i][c]
                       << ", fast " << fast[i][c];
                    a.worst = os.str();
                }
            }
        }
    }
    return a;
}

/// The reference (explained, double) and the fast path's linear colours for one scene and term.
struct Renders {
    HitBuffer hits;
    std::vector<Color> reference, fast;
};

inline Renders render(const Scene& scene, int width, int height, const FastOptions& options = {},
                      Term term = Term::Total) {
    Renders r;
    r.hits = traceHitBuffer(scene, width, height);
    shadeBufferExplained(scene, r.hits, term, r.reference);
    FastRenderer renderer(options);
    renderer.setGeometry(r.hits);
    renderer.shadeLinear(scene, term, r.fast);
    return r;
}

/// The SIMD targets to test: every one this machine runs (the portable one included).
inline std::vector<std::string> targetsToTest() {
    std::vector<std::string> names;
    for (const auto& t : availableSimdTargets()) names.push_back(t.name);
    return names;
}

}  // namespace lightlab::fast::testing
