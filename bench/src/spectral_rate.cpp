// Spectral S1 against S1 in alternating pairs: on a machine whose load changes from second to second,
// two scenes timed a minute apart differ by more than the 5 % to be shown (docs/performance.md#spectral).
#include "spectral_rate.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "measure.hpp"

namespace lightlab::bench {

namespace {

/// The q-quantile of v (0 ≤ q ≤ 1), linear between order statistics.
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const double at = q * double(v.size() - 1);
    const std::size_t i = std::size_t(at);
    if (i + 1 >= v.size()) return v.back();
    return v[i] + (at - double(i)) * (v[i + 1] - v[i]);
}

}  // namespace

PairedRate measureSpectralRate(const std::string& benchDir, int size, unsigned threads, int rounds,
                               double minSampleSeconds) {
    const std::filesystem::path dir(benchDir);
    const Scene rgb = loadScene((dir / "S1.json").string());
    const Scene spectral = loadScene((dir / "S1-spectral.json").string());
    fast::FastOptions options;
    options.threads = threads;
    fast::FastRenderer rgbRenderer(options), spectralRenderer(options);
    rgbRenderer.setGeometry(traceHitBuffer(rgb, size ? size : rgb.width, size ? size : rgb.height));
    spectralRenderer.setGeometry(traceHitBuffer(spectral, size ? size : spectral.width, size ? size : spectral.height));
    std::vector<std::uint8_t> rgba;
    std::vector<double> rgbPlan, spectralPlan;
    auto time = [&](fast::FastRenderer& renderer, const Scene& scene) {
        const double t = timeFrames([&] { renderer.shadeRgba8(scene, Term::Total, rgba); }, 1, minSampleSeconds, false)
                             .medianSeconds;
        (&renderer == &rgbRenderer ? rgbPlan : spectralPlan).push_back(renderer.lastFrame().planSeconds);
        return t;
    };
    time(rgbRenderer, rgb);  // warm both (thread pool, caches) before the first round
    time(spectralRenderer, spectral);

    PairedRate result;
    std::vector<double> ratios, rgbTimes, spectralTimes;
    for (int round = 0; round < rounds; ++round) {
        const double a1 = time(rgbRenderer, rgb);
        const double b1 = time(spectralRenderer, spectral);
        const double b2 = time(spectralRenderer, spectral);
        const double a2 = time(rgbRenderer, rgb);
        // Same pixels and lights: the ratio of rates is the inverse ratio of times.
        ratios.push_back((a1 + a2) / (b1 + b2));
        rgbTimes.insert(rgbTimes.end(), {a1, a2});
        spectralTimes.insert(spectralTimes.end(), {b1, b2});
    }
    result.rounds = rounds;
    result.median = quantile(ratios, 0.5);
    result.lowerQuartile = quantile(ratios, 0.25);
    result.upperQuartile = quantile(ratios, 0.75);
    result.rgbSecondsPerFrame = quantile(rgbTimes, 0.5);
    result.spectralSecondsPerFrame = quantile(spectralTimes, 0.5);
    result.rgbPlanSeconds = quantile(rgbPlan, 0.5);
    result.spectralPlanSeconds = quantile(spectralPlan, 0.5);
    return result;
}

}  // namespace lightlab::bench
