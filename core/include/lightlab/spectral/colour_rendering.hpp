#pragma once
/// \file colour_rendering.hpp
/// The CIE colour rendering index of CIE 13.3 (docs/spectral.md#cri): the special indices R1-R14 of
/// the test-colour samples and the general index Ra, the mean of R1-R8.
#include <array>

#include "lightlab/spectral/colord_data.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/correlated_colour_temperature.hpp"

namespace lightlab {

struct ColourRendering {
    CctResult cct;                   ///< of the test source
    bool daylightReference = false;  ///< the reference: CIE daylight (CCT >= 5000 K) or a blackbody
    /// Distance of the test source from its reference in uv; CIE 13.3 calls Ra meaningful below 5.4e-3.
    double dc = 0;
    std::array<double, 14> special{};  ///< R1 ... R14
    double ra = 0;                     ///< (R1 + ... + R8) / 8
};

/// CIE 13.3's limit for DC.
inline constexpr double kCri133MaxDc = 5.4e-3;

/// Ra and R1-R14 of a light. `band` is the integration step (CIE 13.3: 5 nm). std::invalid_argument
/// for a light without power or without a CCT in range.
ColourRendering colourRendering(const Spectrum& light, const ColordData& data, BandWidth band = BandWidth::Nm5);

}  // namespace lightlab
