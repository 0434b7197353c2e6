#pragma once
/// \file image_ops.hpp
/// Image arithmetic of the lab's views (no lighting): the difference image of the comparison, of the
/// linear values or of what the display step makes of them.
#include <cstdint>
#include <vector>

#include "lightlab/color.hpp"
#include "lightlab/lighting_model.hpp"

namespace lightlab {
struct Scene;
}

namespace lightlab::lab {

struct DifferenceImage {
    std::vector<std::uint8_t> rgba;  ///< gain · |A − B| per channel, clamped, 8 bits
    double maxDifference = 0;        ///< max over pixels and channels of |A − B|
    double meanDifference = 0;       ///< mean over pixels and channels
};

/// |A − B| of two linear images of the same size (returns empty rgba when the sizes differ).
DifferenceImage differenceImage(const std::vector<Color>& a, const std::vector<Color>& b, double gain);

/// |D_A(A) − D_B(B)| after each side's display step (core's applyDisplay: clamp E18 or preserve-hue
/// E19), in displayed values 0…1: the difference the screen shows.
DifferenceImage displayedDifferenceImage(const std::vector<Color>& a, DisplayMode displayA, const std::vector<Color>& b,
                                         DisplayMode displayB, double gain);

/// Whether two scenes differ in their display step and in nothing else (their scene files with the
/// same display mode are equal): then only the difference after the display step shows anything.
bool differOnlyInDisplay(const Scene& a, const Scene& b);

}  // namespace lightlab::lab
