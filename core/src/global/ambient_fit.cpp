// The least-squares ambient intensity (E41): the ambient term is linear in I_a, so the best I_a per
// channel has a closed form.
#include "lightlab/global/ambient_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"

namespace lightlab::global {

AmbientFit fitAmbient(const Scene& local, const std::vector<Color>& globalImage) {
    const std::size_t expected = std::size_t(local.width) * std::size_t(local.height);
    if (globalImage.size() != expected)
        throw std::invalid_argument("fitAmbient: the global image has " + std::to_string(globalImage.size()) +
                                    " pixels, expected " + std::to_string(local.width) + "x" +
                                    std::to_string(local.height) + " = " + std::to_string(expected));
    Scene withoutAmbient = local;
    withoutAmbient.ambient = Color{0, 0, 0};
    withoutAmbient.global.reset();
    const HitBuffer hits = traceHitBuffer(withoutAmbient, local.width, local.height);
    std::vector<Color> direct;
    shadeBufferExplained(withoutAmbient, hits, Term::Total, direct);

    AmbientFit fit;
    Color numerator, denominator;
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        if (!hits.pixels[i].hit()) continue;
        ++fit.pixels;
        const Color& rd = local.objects[std::size_t(hits.pixels[i].object)].material.diffuse;
        numerator += rd * (globalImage[i] - direct[i]);
        denominator += rd * rd;
    }
    for (int c = 0; c < 3; ++c)
        fit.ambient[c] = denominator[c] > 0 ? std::max(0.0, numerator[c] / denominator[c]) : 0.0;
    double withFit = 0, without = 0;
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        if (!hits.pixels[i].hit()) continue;
        const Color& rd = local.objects[std::size_t(hits.pixels[i].object)].material.diffuse;
        const Color residual = direct[i] + rd * fit.ambient - globalImage[i];
        const Color residual0 = direct[i] - globalImage[i];
        for (int c = 0; c < 3; ++c) {
            withFit += residual[c] * residual[c];
            without += residual0[c] * residual0[c];
        }
    }
    if (fit.pixels > 0) {
        fit.rmsError = std::sqrt(withFit / (3.0 * fit.pixels));
        fit.rmsErrorWithoutAmbient = std::sqrt(without / (3.0 * fit.pixels));
    }
    return fit;
}

}  // namespace lightlab::global
