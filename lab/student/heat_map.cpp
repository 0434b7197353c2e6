// The difference image of student mode: |student − reference| per pixel on a log scale.
#include <algorithm>
#include <cmath>

#include "lightlab_student/student_mode.hpp"

namespace lightlab::student {

namespace {

/// The colour ramp, one stop per decade from 1e-5 to 1 (a perceptually ordered dark-to-bright ramp).
constexpr std::array<std::array<double, 3>, 6> kStops{{
    {0.00, 0.00, 0.00},  // 1e-5 and below: no difference
    {0.10, 0.05, 0.45},  // 1e-4: dark blue
    {0.45, 0.10, 0.55},  // 1e-3: purple
    {0.90, 0.35, 0.15},  // 1e-2: orange (about 2.5 of 255 levels)
    {1.00, 0.85, 0.10},  // 1e-1: yellow
    {1.00, 1.00, 1.00},  // 1 and above: white
}};
constexpr std::array<std::uint8_t, 3> kNonFinite{255, 0, 255};
constexpr std::array<std::uint8_t, 3> kBackground{40, 40, 40};

std::uint8_t level(double v) { return std::uint8_t(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

}  // namespace

std::array<std::uint8_t, 3> heatColor(double difference) {
    if (!std::isfinite(difference)) return kNonFinite;
    const double position = std::clamp(std::log10(std::max(difference, 1e-12)) + 5.0, 0.0, 5.0);  // 0 .. 5 decades
    const std::size_t i = std::min<std::size_t>(std::size_t(position), 4);
    const double f = position - double(i);
    std::array<std::uint8_t, 3> c{};
    for (std::size_t k = 0; k < 3; ++k) c[k] = level((1 - f) * kStops[i][k] + f * kStops[i + 1][k]);
    return c;
}

HeatMap differenceHeatMap(const HitBuffer& hits, const std::vector<Color>& student, const std::vector<Color>& reference,
                          double threshold) {
    HeatMap map;
    map.width = hits.width;
    map.height = hits.height;
    map.threshold = threshold;
    map.rgba8.assign(hits.pixels.size() * 4, 255);
    map.difference.assign(hits.pixels.size(), 0.0f);
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        std::array<std::uint8_t, 3> c = kBackground;
        if (hits.pixels[i].hit() && i < student.size() && i < reference.size()) {
            const Color d = student[i] - reference[i];
            const double difference = std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)});
            if (!std::isfinite(difference)) {
                ++map.nonFinitePixels;
            } else {
                map.maxDifference = std::max(map.maxDifference, difference);
                if (difference > threshold) ++map.differingPixels;
            }
            c = heatColor(difference);
            map.difference[i] = float(difference);
        }
        for (std::size_t k = 0; k < 3; ++k) map.rgba8[4 * i + k] = c[k];
    }
    return map;
}

}  // namespace lightlab::student
