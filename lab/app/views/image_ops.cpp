#include "app/views/image_ops.hpp"

#include <cmath>

#include "lightlab/display.hpp"

namespace lightlab::lab {

DifferenceImage differenceImage(const std::vector<Color>& a, const std::vector<Color>& b, double gain) {
    DifferenceImage d;
    if (a.size() != b.size() || a.empty()) return d;
    d.rgba.resize(a.size() * 4);
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double diff = std::abs(a[i][c] - b[i][c]);
            d.maxDifference = std::max(d.maxDifference, diff);
            sum += diff;
            d.rgba[4 * i + std::size_t(c)] = toLevel8(gain * diff);
        }
        d.rgba[4 * i + 3] = 255;
    }
    d.meanDifference = sum / (3.0 * double(a.size()));
    return d;
}

}  // namespace lightlab::lab
