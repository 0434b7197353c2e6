#pragma once
/// \file spectral_shading.hpp
/// The lecture's model per wavelength (E34, docs/spectral.md#scenes). The geometric factors of E16
/// (max(0, n·l), the specular power, attenuation, spot) do not depend on λ: they come from the
/// explained path run on the scene's geometric twin (every light colour and reflectance 1). The colour
/// is then, per wavelength λ_i of the scene's band width,
///   I(λ) = a r_d(λ) Î_a(λ) + Σ_j (w_dj r_d(λ) + w_sj r_s(λ)) Î_j(λ)
/// integrated against the colour-matching functions to XYZ (E28) and converted to linear sRGB (E29)
/// after the white balance (E30). Because the sum is linear, each (light, material, term) pair can
/// be integrated once per frame instead (SpectralPalette): the fast path shades those colours in RGB.
#include <vector>

#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"
#include "lightlab/spectral/colorimetry.hpp"

namespace lightlab {

/// Whether the scene is shaded per wavelength (it has spectral settings).
inline bool isSpectral(const Scene& scene) { return scene.spectral.has_value(); }

/// The luminance Y of a linear sRGB colour (the middle row of the sRGB matrix's inverse, E29): what a
/// light's spectrum is scaled to, and the constant reflectance of a colour without a spectrum.
double luminanceOf(const Color& linearSrgb);

/// The scene's spectra sampled at its band width, normalised (E34): every light's Î_j with
/// Σ_i Î_j(λ_i) ȳ(λ_i) Δλ = the luminance of its intensity, the ambient Î_a likewise, and every
/// object's r_d and r_s. Made once per frame.
class SpectralFrame {
public:
    /// `scene` must have spectral settings. Throws InputError when colord's data are missing.
    explicit SpectralFrame(const Scene& scene);

    BandWidth band() const { return band_; }
    const std::vector<double>& wavelengthsNm() const { return nm_; }
    const std::vector<double>& light(int j) const { return lights_[std::size_t(j)]; }
    const std::vector<double>& ambient() const { return ambient_; }
    const std::vector<double>& diffuse(int object) const { return diffuse_[std::size_t(object)]; }
    const std::vector<double>& specular(int object) const { return specular_[std::size_t(object)]; }
    std::size_t lightCount() const { return lights_.size(); }
    std::size_t objectCount() const { return diffuse_.size(); }
    /// x̄(λ_i) Δλ, ȳ(λ_i) Δλ, z̄(λ_i) Δλ.
    const std::vector<double>& xBar() const { return x_; }
    const std::vector<double>& yBar() const { return y_; }
    const std::vector<double>& zBar() const { return z_; }
    /// XYZ (white Y = 1) to the shown linear sRGB: the sRGB matrix after the white balance (E29, E30).
    const Mat3& xyzToRgb() const { return toRgb_; }

    /// Σ_i v(λ_i) (x̄, ȳ, z̄)(λ_i) Δλ of values at wavelengthsNm() (E28, without a normalising k).
    Xyz xyzOf(const std::vector<double>& values) const;
    /// The same for the product a(λ_i) b(λ_i).
    Xyz xyzOfProduct(const std::vector<double>& a, const std::vector<double>& b) const;
    Color rgbOf(const Xyz& xyz) const;

private:
    BandWidth band_;
    std::vector<double> nm_, x_, y_, z_, ambient_;
    std::vector<std::vector<double>> lights_, diffuse_, specular_;
    Mat3 toRgb_;
};

/// The scene without spectra, every light colour 1 (0 for a light of zero luminance), every r_d 1,
/// r_s 1 (0 where the specular spectrum, or the grey r_s, is 0), I_a 1 (0 without ambient light):
/// the explained path on it gives the geometric weights w_dj (the diffuse term), w_sj (the specular
/// term) and a (the ambient term) of E34 as the red channel.
Scene geometricScene(const Scene& scene);

/// Each (light, object, term) pair's colour integrated once (E34): D_jm from r_d Î_j, S_jm from
/// r_s Î_j, A_m from r_d Î_a, in the shown linear sRGB.
class SpectralPalette {
public:
    explicit SpectralPalette(const SpectralFrame& frame);
    const Color& diffuse(int light, int object) const { return d_[index(light, object)]; }
    const Color& specular(int light, int object) const { return s_[index(light, object)]; }
    const Color& ambient(int object) const { return a_[std::size_t(object)]; }

private:
    std::size_t index(int light, int object) const { return std::size_t(light) * objects_ + std::size_t(object); }
    std::size_t objects_ = 0;
    std::vector<Color> d_, s_, a_;
};

/// One point shaded per wavelength: the spectral radiance of each term, its XYZ and its colour.
struct SpectralShade {
    std::vector<double> ambient, diffuse, specular;  ///< per term, at the frame's wavelengths
    std::vector<double> total;                       ///< their sum I(λ)
    Xyz xyzAmbient, xyzDiffuse, xyzSpecular, xyzTotal;
    Color rgbAmbient, rgbDiffuse, rgbSpecular, rgbTotal;  ///< linear sRGB, before the display step
};

/// The explained path's result at a point of a scene with spectra, term by term (E34): `geometric` is
/// the point shaded on geometricScene() (the weights a, w_dj, w_sj in its red channel); each term
/// becomes its weight times the palette's integrated colour for `object`, then the sums, the total and
/// the display step. A light's `delivered` stays the twin's.
ShadeResult withSpectralColours(ShadeResult geometric, const SpectralPalette&, int object, DisplayMode);

/// E34 for one point, from the explained path's result on geometricScene() (its weights).
SpectralShade shadeSpectral(const SpectralFrame& frame, const ShadeResult& geometric, int object);
/// One term of E34 for one point, per wavelength, as linear sRGB.
Color shadeSpectralTerm(const SpectralFrame& frame, const ShadeResult& geometric, int object, Term term);
/// The same colour from the palette (the integrated colours, E34): what the fast path computes.
Color paletteTerm(const SpectralPalette& palette, const ShadeResult& geometric, int object, Term term);

/// The explained path over a whole buffer of a scene with spectra (double, per wavelength, all cores).
void shadeBufferSpectral(const Scene& scene, const HitBuffer& hits, Term term, std::vector<Color>& out);

}  // namespace lightlab
