#pragma once
/// \file colorimetry.hpp
/// From a spectrum to colour (docs/spectral.md#colorimetry): tristimulus values XYZ against the CIE 1931
/// 2° observer, chromaticity, CIE 1960 uv, linear sRGB and a white balance.
///
/// Normalisation (docs/spectral.md#normalisation): a light's XYZ is scaled so that its Y = 100; a
/// surface's XYZ under a light is scaled so that the perfect white (reflectance 1) under that light
/// has Y = 100. Linear sRGB takes XYZ on that scale and gives (1, 1, 1) for the D65 white.
#include <string>
#include <vector>

#include "lightlab/spectral/colord_data.hpp"
#include "lightlab/spectral/spectrum.hpp"

namespace lightlab {

struct Xyz {
    double X = 0, Y = 0, Z = 0;
};
struct Chromaticity {
    double x = 0, y = 0;
};
/// CIE 1960 UCS coordinates u, v (docs/spectral.md#uv).
struct Uv {
    double u = 0, v = 0;
};
struct LinearRgb {
    double r = 0, g = 0, b = 0;
};
/// A 3×3 matrix, m[row][column], applied to column vectors.
struct Mat3 {
    double m[3][3] = {};
    Xyz apply(const Xyz& c) const;
};
Mat3 operator*(const Mat3& a, const Mat3& b);
Mat3 inverse(const Mat3& a);

/// The wavelength step of the sums (docs/spectral.md#band-width). 1 nm is the reference.
enum class BandWidth { Nm1 = 1, Nm5 = 5, Nm10 = 10, Nm20 = 20 };
/// 1, 5, 10 or 20; anything else is an InputError naming `field` and the value.
BandWidth bandWidthFromNm(double nm, const std::string& field);
inline double stepNm(BandWidth b) { return double(static_cast<int>(b)); }

/// The colour-matching functions sampled at one band width, from 380 to 780 nm: what every sum of
/// tristimulus values multiplies with (docs/spectral.md#xyz). Made once, used for many spectra.
class SampledObserver {
public:
    SampledObserver(const ColourMatchingFunctions& cmf, BandWidth band);
    BandWidth band() const { return band_; }
    const std::vector<double>& wavelengthsNm() const { return nm_; }
    /// Σ S(λ) x̄(λ) Δλ, Σ S(λ) ȳ(λ) Δλ, Σ S(λ) z̄(λ) Δλ over the sample wavelengths (docs/spectral.md#xyz).
    Xyz sums(const Spectrum& s) const;
    /// The same sums for the product of two spectra (reflectance × light).
    Xyz sums(const Spectrum& a, const Spectrum& b) const;
    /// The sums for values given at wavelengthsNm() (a computed spectrum, such as Planck's law).
    Xyz sumsOfValues(const std::vector<double>& values) const;

private:
    BandWidth band_;
    std::vector<double> nm_, x_, y_, z_;
};

/// A light's XYZ with Y = 100 (docs/spectral.md#normalisation). A light without power in 380-780 nm
/// (Y sum 0) is std::invalid_argument: colour is undefined there.
Xyz lightXyz(const Spectrum& light, const SampledObserver& observer);
/// A surface's XYZ under a light, the perfect white under that light at Y = 100.
Xyz surfaceXyz(const Spectrum& reflectance, const Spectrum& light, const SampledObserver& observer);

/// x = X / (X + Y + Z), y = Y / (X + Y + Z); (0, 0) for black.
Chromaticity chromaticity(const Xyz& c);
/// CIE 1960 UCS: u = 4X / (X + 15Y + 3Z), v = 6Y / (X + 15Y + 3Z) (docs/spectral.md#uv).
Uv uv1960(const Xyz& c);
Uv uv1960(const Chromaticity& c);
/// XYZ with the given Y from a chromaticity.
Xyz xyzFromChromaticity(const Chromaticity& c, double Y);

/// XYZ (white Y = 100) to linear sRGB: the matrix made from the IEC 61966-2-1 primaries and its D65
/// white, x = 0.3127, y = 0.3290 (docs/spectral.md#srgb).
Mat3 xyzToLinearSrgbMatrix();
LinearRgb linearSrgbFromXyz(const Xyz& c);

/// White balance: none, von Kries (Hunt-Pointer-Estevez cone space) or Bradford (docs/spectral.md#white-balance).
enum class WhiteBalance { None, VonKries, Bradford };
/// The chromatic-adaptation matrix that takes colours seen under `fromWhite` to how they look under
/// `toWhite` (both XYZ of the whites); the identity for WhiteBalance::None.
Mat3 chromaticAdaptation(const Xyz& fromWhite, const Xyz& toWhite, WhiteBalance method);

}  // namespace lightlab
