#pragma once
/// \file display.hpp
/// The display step: the named last stage between the model's linear colour and the screen.
#include <array>
#include <cstdint>

#include "lightlab/color.hpp"
#include "lightlab/lighting_model.hpp"

namespace lightlab {

/// Apply the display step to a linear colour: clamp each channel (E18) or keep hue and saturation
/// (E19). NaN channels (never produced by core) become 0.
template <class Real> ColorT<Real> applyDisplay(DisplayMode mode, ColorT<Real> c) {
    for (int i = 0; i < 3; ++i)
        if (!(c[i] > Real(0))) c[i] = Real(0);  // negatives and NaN to 0
    if (mode == DisplayMode::Clamp) {
        for (int i = 0; i < 3; ++i) c[i] = std::min(c[i], Real(1));
        return c;
    }
    // PreserveHue: one common scale keeps the ratios r:g:b, i.e. hue and saturation.
    const Real largest = maxChannel(c);
    if (largest > Real(1)) {
        if (std::isinf(largest)) {  // keep what can be kept: infinite channels to 1, the others to 0
            for (int i = 0; i < 3; ++i) c[i] = std::isinf(c[i]) ? Real(1) : Real(0);
            return c;
        }
        c = c / largest;
    }
    return c;
}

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
