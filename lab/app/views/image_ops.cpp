#include "app/views/image_ops.hpp"

#include <cmath>

#include "lightlab/display.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/scene_io.hpp"

namespace lightlab::lab {

namespace {
template <class Transform>
DifferenceImage differenceOf(const std::vector<Color>& a, const std::vector<Color>& b, double gain, Transform ta,
                             Transform tb) {
    DifferenceImage d;
    if (a.size() != b.size() || a.empty()) return d;
    d.rgba.resize(a.size() * 4);
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Color ca = ta(a[i]), cb = tb(b[i]);
        for (int c = 0; c < 3; ++c) {
            const double diff = std::abs(ca[c] - cb[c]);
            d.maxDifference = std::max(d.maxDifference, diff);
            sum += diff;
            d.rgba[4 * i + std::size_t(c)] = toLevel8(gain * diff);
        }
        d.rgba[4 * i + 3] = 255;
    }
    d.meanDifference = sum / (3.0 * double(a.size()));
    return d;
}
}  // namespace

DifferenceImage differenceImage(const std::vector<Color>& a, const std::vector<Color>& b, double gain) {
    auto same = [](const Color& c) { return c; };
    return differenceOf(a, b, gain, same, same);
}

DifferenceImage displayedDifferenceImage(const std::vector<Color>& a, DisplayMode displayA, const std::vector<Color>& b,
                                         DisplayMode displayB, double gain) {
    using Display = Color (*)(const Color&);
    // Two plain functions (not lambdas of different types), so that one Transform type serves both sides.
    static const Display clamp = [](const Color& c) { return applyDisplay(DisplayMode::Clamp, c); };
    static const Display hue = [](const Color& c) { return applyDisplay(DisplayMode::PreserveHue, c); };
    return differenceOf(a, b, gain, displayA == DisplayMode::Clamp ? clamp : hue,
                        displayB == DisplayMode::Clamp ? clamp : hue);
}

bool differOnlyInDisplay(const Scene& a, const Scene& b) {
    if (a.display == b.display) return false;
    Scene sameDisplay = b;
    sameDisplay.display = a.display;
    return sceneToJson(a) == sceneToJson(sameDisplay);
}

}  // namespace lightlab::lab
