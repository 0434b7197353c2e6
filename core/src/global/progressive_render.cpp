// Progressive accumulation of the estimator (E38) with its standard error per pixel (E39).
#include "lightlab/global/progressive_render.hpp"

#include <stdexcept>
#include <string>

#include "lightlab/parallel.hpp"
#include "path_tracer.hpp"

namespace lightlab::global {

ProgressiveRender::ProgressiveRender(const Scene& scene, const GlobalSettings& settings)
    : ProgressiveRender(scene, settings, scene.width, scene.height) {}

ProgressiveRender::ProgressiveRender(const Scene& scene, const GlobalSettings& settings, int width, int height)
    : scene_(scene), settings_(settings) {
    validate(settings_);
    if (width < 1 || height < 1)
        throw std::invalid_argument("ProgressiveRender: image size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is not allowed, expected at least 1x1");
    hits_ = traceHitBuffer(scene_, width, height);
    reset();
}

void ProgressiveRender::reset() {
    const std::size_t n = hits_.pixels.size();
    mean_.assign(n, scene_.background);
    sum_.assign(n, Color{});
    sumSquares_.assign(n, Color{});
    passes_ = 0;
}

void ProgressiveRender::addPasses(int n) {
    if (n < 0)
        throw std::invalid_argument("ProgressiveRender::addPasses: " + std::to_string(n) + " passes, expected >= 0");
    if (n == 0) return;
    const int firstPass = passes_;
    const int width = hits_.width;
    // One row of pixels per chunk: every pixel's paths depend on its own seeds only (E39), so any
    // split over threads gives the same sums.
    parallelFor(
        hits_.pixels.size(), std::size_t(width),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const PixelHit& px = hits_.pixels[i];
                if (!px.hit()) continue;
                const int x = int(i % std::size_t(width)), y = int(i / std::size_t(width));
                const detail::PixelContext context = detail::preparePixel(scene_, settings_, px);
                for (int pass = firstPass; pass < firstPass + n; ++pass) {
                    SampleSequence random(detail::pixelPassSeed(settings_.seed, x, y, pass));
                    for (int s = 0; s < settings_.samples; ++s) {
                        const Color v = detail::pathValue(settings_, context,
                                                          detail::samplePath(scene_, settings_, context, random));
                        sum_[i] += v;
                        sumSquares_[i] += v * v;
                    }
                }
                mean_[i] = sum_[i] / double((firstPass + n) * settings_.samples);
            }
        },
        threads_);
    passes_ += n;
}

std::vector<Color> ProgressiveRender::standardError() const {
    std::vector<Color> se(hits_.pixels.size(), Color{});
    const double count = double(passes_) * settings_.samples;
    if (count < 2) return se;
    for (std::size_t i = 0; i < se.size(); ++i) {
        if (!hits_.pixels[i].hit()) continue;
        for (int c = 0; c < 3; ++c) se[i][c] = detail::standardErrorOfMean(sum_[i][c], sumSquares_[i][c], count);
    }
    return se;
}

}  // namespace lightlab::global
