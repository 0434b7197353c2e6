// Exercise 14: A spectrum and a reflectance to XYZ and linear sRGB (docs/equations.md#e28, #e29).
// Correct alternative: float sums with the band width applied once, and IEC 61966-2-1's four-decimal matrix.
#include <cmath>
#include <vector>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// A surface's colour under a light, from their spectra (E28, docs/spectral.md#normalisation):
///
///     the light S, the reflectance r and the colour-matching functions x̄, ȳ, z̄ are all sampled at
///     the same wavelengths λ_i = λ_0 + i Δλ (i = 0 … n − 1); Δλ = bandNm, the band width in nm
///     lightY = Σ_i S(λ_i) ȳ(λ_i) Δλ                             ∫ ȳ S dλ as a sum over bands of width Δλ
///     k = 100 / lightY                                          the perfect white (r = 1) gets Y = 100
///     (X, Y, Z) = k · Σ_i r(λ_i) S(λ_i) (x̄(λ_i), ȳ(λ_i), z̄(λ_i)) Δλ
///
/// light, reflectance, cmf.xBar, cmf.yBar and cmf.zBar have the same length n ≥ 1; bandNm > 0.
/// Edge cases: a light without luminous power (lightY = 0) has no colour: return lightY = 0 and
/// XYZ = (0, 0, 0), never a NaN; a single band (n = 1) is a sum of one term; lightY is an integral,
/// so it grows with Δλ when the same values are summed at a wider band width.
SurfaceXyz spectrumToXyz(const std::vector<float>& light, const std::vector<float>& reflectance,
                         const ColourMatching& cmf, float bandNm) {
    // Everything in float, in another order: the band width applied once at the end.
    float lightY = 0;
    Vec3 sum(0.0f);
    for (std::size_t i = 0; i < light.size(); ++i) {
        lightY += light[i] * cmf.yBar[i];
        sum += (reflectance[i] * light[i]) * Vec3(cmf.xBar[i], cmf.yBar[i], cmf.zBar[i]);
    }
    SurfaceXyz result;
    result.lightY = lightY * bandNm;
    if (lightY > 0) result.xyz = sum * (100.0f / lightY);
    return result;
}

/// XYZ on the scale "white Y = 100" to linear sRGB (E29, docs/spectral.md#srgb):
///
///     (R, G, B) = M · (X, Y, Z) / 100,   M = |  3.2406  −1.5372  −0.4986 |
///                                            | −0.9689   1.8758   0.0415 |
///                                            |  0.0557  −0.2040   1.0570 |
///
/// M (row by row: R = 3.2406 X − 1.5372 Y − 0.4986 Z, …) is made from the sRGB primaries R (0.64, 0.33),
/// G (0.30, 0.60), B (0.15, 0.06) and the D65 white (0.3127, 0.3290); IEC 61966-2-1 prints it to four
/// decimals (above), which the grader accepts. To eight digits it is (3.2409699, −1.5373832, −0.4986108),
/// (−0.9692436, 1.8759675, 0.0415551), (0.0556301, −0.2039770, 1.0569715): with these the lab's images of
/// scenes with spectra are core's to the last 8-bit level (four decimals may differ by one level).
/// The result is linear: no transfer curve (that belongs to the display step), no clamping, so
/// colours outside the sRGB gamut have negative channels. D65's white (95.047, 100, 108.883) gives
/// (1, 1, 1).
Color xyzToLinearSrgb(Vec3 xyz) {
    const Vec3 c = xyz / 100.0f;
    return {3.2406f * c.x - 1.5372f * c.y - 0.4986f * c.z, -0.9689f * c.x + 1.8758f * c.y + 0.0415f * c.z,
            0.0557f * c.x - 0.2040f * c.y + 1.0570f * c.z};
}

}  // namespace lightlab::exercise
