#pragma once
/// \file ciede2000.hpp
/// CIELAB and the CIEDE2000 colour difference (docs/spectral.md#ciede2000).
#include "lightlab/spectral/colorimetry.hpp"

namespace lightlab {

struct Lab {
    double L = 0, a = 0, b = 0;
};

/// CIE 1976 L*a*b* of `c` relative to the white `white` (same scale, docs/spectral.md#lab).
Lab labFromXyz(const Xyz& c, const Xyz& white);
/// ΔE00 between two CIELAB colours with kL = kC = kH = 1 (docs/spectral.md#ciede2000).
double deltaE2000(const Lab& a, const Lab& b);
/// ΔE00 between two XYZ colours seen against the same white.
double deltaE2000(const Xyz& a, const Xyz& b, const Xyz& white);

}  // namespace lightlab
