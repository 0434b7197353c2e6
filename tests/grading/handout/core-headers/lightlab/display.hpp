#pragma once
/// \file display.hpp
/// The display step: the named last stage between the model's linear colour and the screen (the
/// handout's form: applyDisplay declared only).
#include <array>
#include <cstdint>

#include "lightlab/color.hpp"
#include "lightlab/lighting_model.hpp"

namespace lightlab {

/// Apply the display step to a linear colour: clamp each channel (E18) or keep hue and saturation
/// (E19). Its code is in the prebuilt library (docs/grading.md#the-handout-without-core-source).
template <class Real> ColorT<Real> applyDisplay(DisplayMode mode, ColorT<Real> c);

/// Which channels exceed 1 before the display step (for the lab's false-colour mode).
template <class Real> std::array<bool, 3> channelsOverRange(const ColorT<Real>& c) {
    return {c.r > Real(1), c.g > Real(1), c.b > Real(1)};
}

/// A displayed value in [0, 1] to an 8-bit level: round(255 v) (E20), no transfer curve (conventions.hpp).
inline std::uint8_t toLevel8(double v) {
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    return static_cast<std::uint8_t>(v * 255.0 + 0.5);
}

}  // namespace lightlab
