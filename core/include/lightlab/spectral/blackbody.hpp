#pragma once
/// \file blackbody.hpp
/// Computed spectra: a blackbody (Planck's law, docs/spectral.md#planck) and CIE daylight at a
/// correlated colour temperature (docs/spectral.md#daylight).
#include "lightlab/spectral/colord_data.hpp"
#include "lightlab/spectral/spectrum.hpp"

namespace lightlab {

/// The second radiation constant c2 = hc/k (CODATA 2018), m·K.
inline constexpr double kPlanckC2 = 1.438776877e-2;

/// Planck's spectral radiant exitance at wavelength `nm` and temperature `kelvin`, relative:
/// λ^-5 / (exp(c2 / (λ T)) - 1) with λ in metres, divided by its value at 560 nm (docs/spectral.md#planck).
double planckRelative(double nm, double kelvin);

/// A blackbody's spectrum from 360 to 830 nm at 1 nm, 1 at 560 nm. `kelvin` must be finite and in
/// [100, 1e6] (std::invalid_argument otherwise; readers of user input check first).
Spectrum blackbodySpectrum(double kelvin);

/// CIE daylight of correlated colour temperature `kelvin` in [4000, 25000] K, from the basis S0, S1, S2
/// on the basis' own wavelengths (docs/spectral.md#daylight). std::invalid_argument outside the range.
Spectrum daylightSpectrum(double kelvin, const DaylightBasis& basis);

}  // namespace lightlab
