#pragma once
/// \file correlated_colour_temperature.hpp
/// The correlated colour temperature (docs/spectral.md#cct): the temperature of the blackbody whose
/// chromaticity lies closest to the given one in the CIE 1960 uv diagram, found by a search along the
/// Planckian locus computed with the same observer and band width.
#include "lightlab/spectral/colorimetry.hpp"

namespace lightlab {

struct CctResult {
    double kelvin = 0;  ///< the correlated colour temperature
    double duv = 0;     ///< signed distance from the locus in uv: > 0 above it (towards green)
    /// false when the closest point is an end of the searched range (1000 K or 100000 K): the
    /// chromaticity is too far from the locus for a correlated colour temperature.
    bool inRange = true;
};

/// The locus point of a blackbody at `kelvin` (Planck's law integrated with `observer`).
Uv planckianUv(double kelvin, const SampledObserver& observer);

/// The CCT of a chromaticity given in uv, searched in 1000-100000 K.
CctResult correlatedColourTemperature(const Uv& uv, const SampledObserver& observer);

}  // namespace lightlab
