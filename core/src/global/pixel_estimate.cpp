// One pixel's terms beyond the local model (E35-E39), for `lightlab shade` and the lab's inspector.
#include "lightlab/global/pixel_estimate.hpp"

#include <stdexcept>
#include <string>

#include "lightlab/hit_buffer.hpp"
#include "path_tracer.hpp"

namespace lightlab::global {

namespace {
/// Running sums of one colour for its mean and standard error (E39).
struct ColorStatistics {
    Color sum, sumSquares;
    void add(const Color& v) {
        sum += v;
        sumSquares += v * v;
    }
    Color mean(int n) const { return sum / double(n); }
    Color standardError(int n) const {
        Color se;
        for (int c = 0; c < 3; ++c) se[c] = detail::standardErrorOfMean(sum[c], sumSquares[c], n);
        return se;
    }
};
}  // namespace

GlobalPixel estimatePixel(const Scene& scene, const GlobalSettings& settings, int x, int y, int samples) {
    return estimatePixel(scene, settings, x, y, samples, scene.width, scene.height);
}

GlobalPixel estimatePixel(const Scene& scene, const GlobalSettings& settings, int x, int y, int samples, int width,
                          int height) {
    validate(settings);
    if (x < 0 || y < 0 || x >= width || y >= height)
        throw std::invalid_argument("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                                    std::to_string(width) + "x" + std::to_string(height) + " image");
    if (samples < 1)
        throw std::invalid_argument("estimatePixel: " + std::to_string(samples) + " samples, expected at least 1");
    GlobalPixel result;
    result.visibility.assign(scene.lights.size(), 1.0);
    const detail::PixelContext context = detail::preparePixel(scene, settings, tracePixel(scene, x, y, width, height));
    if (!context.hit) return result;
    result.hit = true;
    result.direct = context.local.diffuseSum + context.local.specularSum;
    result.ambient = context.local.ambient;
    result.emission = settings.surfaceEmission;
    ColorStatistics direct, indirect, total;
    std::vector<double> visibilitySum(scene.lights.size(), 0.0), visibility;
    // The paths of passes 0, 1, ... in the order a ProgressiveRender draws them (E39).
    int drawn = 0;
    for (int pass = 0; drawn < samples; ++pass) {
        SampleSequence random(detail::pixelPassSeed(settings.seed, x, y, pass));
        for (int s = 0; s < settings.samples && drawn < samples; ++s, ++drawn) {
            const detail::PathSample p = detail::samplePath(scene, settings, context, random, &visibility);
            direct.add(p.directShadowed);
            indirect.add(p.indirect);
            total.add(detail::pathValue(settings, context, p));
            for (std::size_t j = 0; j < visibility.size(); ++j) visibilitySum[j] += visibility[j];
        }
    }
    result.samples = samples;
    result.directShadowed = direct.mean(samples);
    result.indirect = indirect.mean(samples);
    result.indirectStdError = indirect.standardError(samples);
    result.total = total.mean(samples);
    result.totalStdError = total.standardError(samples);
    for (std::size_t j = 0; j < visibilitySum.size(); ++j) result.visibility[j] = visibilitySum[j] / samples;
    return result;
}

}  // namespace lightlab::global
