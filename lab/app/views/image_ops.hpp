#pragma once
/// \file image_ops.hpp
/// Image arithmetic of the lab's views (no lighting): the difference image of the comparison.
#include <cstdint>
#include <vector>

#include "lightlab/color.hpp"

namespace lightlab::lab {

struct DifferenceImage {
    std::vector<std::uint8_t> rgba;  ///< gain · |A − B| per channel, clamped, 8 bits
    double maxDifference = 0;        ///< max over pixels and channels of |A − B| (linear, before the display step)
    double meanDifference = 0;       ///< mean over pixels and channels
};

/// |A − B| of two linear images of the same size (returns empty rgba when the sizes differ).
DifferenceImage differenceImage(const std::vector<Color>& a, const std::vector<Color>& b, double gain);

}  // namespace lightlab::lab
