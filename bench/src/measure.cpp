// Timing and accuracy (measure.hpp).
#include "measure.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace lightlab::bench {

Timing timeFrames(const std::function<void()>& frame, int samples, double minSampleSeconds, bool warmUp) {
    using Clock = std::chrono::steady_clock;
    if (warmUp) frame();  // caches, page faults, thread start
    std::vector<double> perFrame;
    int frames = 1;
    for (int s = 0; s < std::max(1, samples); ++s) {
        const auto t0 = Clock::now();
        int done = 0;
        double elapsed = 0;
        do {
            frame();
            ++done;
            elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        } while (elapsed < minSampleSeconds);
        perFrame.push_back(elapsed / done);
        frames = done;
    }
    std::sort(perFrame.begin(), perFrame.end());
    Timing t;
    t.samples = int(perFrame.size());
    const std::size_t mid = perFrame.size() / 2;
    t.medianSeconds = perFrame.size() % 2 ? perFrame[mid] : 0.5 * (perFrame[mid - 1] + perFrame[mid]);
    t.minSeconds = perFrame.front();
    t.framesPerSample = frames;
    return t;
}

std::vector<std::uint8_t> coneEdgePixels(const Scene& scene, const HitBuffer& hits) {
    std::vector<std::uint8_t> edge(hits.pixels.size(), 0);
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        const PixelHit& px = hits.pixels[i];
        if (!px.hit()) continue;
        for (const Light& light : scene.lights) {
            const auto* spot = std::get_if<SpotLight>(&light.source);
            if (!spot || !light.enabled || spot->cutoffDeg >= 180) continue;
            const Vec3 toLight = spot->position - px.position;
            const double len = glm::length(toLight);
            if (!(len > 0)) continue;
            const double cosAlpha = glm::dot(glm::normalize(spot->axis), -toLight / len);
            if (std::abs(cosAlpha - std::cos(spot->cutoffDeg * std::numbers::pi / 180.0)) < 1e-6) edge[i] = 1;
        }
    }
    return edge;
}

Accuracy measureAccuracy(const HitBuffer& hits, const std::vector<std::uint8_t>& edges,
                         const std::vector<Color>& referenceLinear, const std::vector<std::uint8_t>& referenceRgba,
                         const std::vector<Color>& linear, const std::vector<std::uint8_t>& rgba) {
    Accuracy a;
    double sumSquares = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        if (!hits.pixels[i].hit()) continue;
        int levels = 0;
        for (int c = 0; c < 3; ++c)
            levels = std::max(levels, std::abs(int(rgba[4 * i + c]) - int(referenceRgba[4 * i + c])));
        if (edges[i]) {
            ++a.edgePixels;
            a.edgeMaxLevelDiff = std::max(a.edgeMaxLevelDiff, levels);
            continue;
        }
        a.maxLevelDiff = std::max(a.maxLevelDiff, levels);
        for (int c = 0; c < 3; ++c) {
            const double err = std::abs(linear[i][c] - referenceLinear[i][c]);
            a.maxAbsError = std::max(a.maxAbsError, err);
            sumSquares += err * err;
            ++count;
        }
    }
    a.rmsError = count ? std::sqrt(sumSquares / double(count)) : 0;
    return a;
}

}  // namespace lightlab::bench
