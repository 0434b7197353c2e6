#pragma once
/// \file spectrum_view.hpp
/// What the lab's spectrum panel shows for the pinned pixel of a scene with spectra
/// (docs/spectral.md#in-the-lab), as data: each light's normalised Î_j(λ), the object's r_d(λ) and
/// r_s(λ), the products r_d Î_j and r_s Î_j, the colour-matching functions, the pixel's XYZ and linear
/// sRGB of the model per wavelength (E34) beside the RGB model's (E16), and for each light its
/// chromaticity, CCT and colour rendering (CIE 13.3). No lighting is computed here: every number comes
/// from core (spectral_shading.hpp, colorimetry.hpp, spectrum_summary.hpp). Drawing: ui/spectrum_panel.cpp.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/state/lab_state.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/spectrum_summary.hpp"

namespace lightlab::lab {

/// One plotted curve, sampled at SpectrumView::nm.
struct SpectrumCurve {
    enum class Kind { Light, Diffuse, Specular, DiffuseProduct, SpecularProduct, ColourMatching };
    Kind kind = Kind::Light;
    int light = -1;              ///< the light of Light and the products, else -1
    std::string key;             ///< "light[0]", "r_d", "r_s", "r_d*light[0]", "r_s*light[0]", "x_bar", ...
    std::vector<double> values;  ///< at SpectrumView::nm
};

/// A light's colour (docs/spectral.md#check): x, y at 5 nm, the CCT at 1 nm and Ra, R1-R14 at 5 nm.
struct LightColour {
    int light = -1;
    std::string name;
    bool known = false;  ///< false: no colour rendering (no CCT in range); `error` says why
    SpectrumSummary summary;
    std::string error;
};

struct SpectrumView {
    bool spectral = false;  ///< the scene has spectra (the panel is shown only then)
    bool hasPoint = false;  ///< a pinned pixel on an object
    int object = -1;
    std::string objectName;
    double bandNm = 1;
    std::vector<double> nm;  ///< the scene's wavelengths λ_i = 380 nm + i Δλ
    std::vector<SpectrumCurve> curves;
    Xyz xyz;              ///< of the pixel (white Y = 1), E28
    Color rgbSpectral;    ///< its linear sRGB after the white balance (E29, E30), before the display step
    Color rgbModel;       ///< the RGB model's total at the same point (E16)
    Color shownSpectral;  ///< after the display step
    std::vector<LightColour> lights;
};

/// The panel's data for a pin (nullptr: none pinned). For a scene without spectra only `spectral`.
SpectrumView spectrumView(const Scene&, const Pin*);

/// The inspector's numbers on a scene with spectra: the explained path's vectors and geometric
/// factors with every colour taken from the model per wavelength (E34): r_d ∘ I_a becomes a r_d Î_a,
/// each light's diffuse and specular term w_dj r_d Î_j and w_sj r_s Î_j, integrated to linear sRGB; the
/// delivered light f_j Î_j. nullopt for a scene without spectra.
std::optional<ShadeResult> spectralShadeResult(const Scene&, const SurfacePointT<double>& point, int object);

/// What the spectrum tab drew in the last frame (for scripts and the state dump).
struct SpectrumPanelUi {
    bool drawn = false;                    ///< the tab was open and drew its plots
    int plots = 0;                         ///< plot boxes drawn
    std::vector<std::string> curvesDrawn;  ///< SpectrumCurve::key of every curve drawn, in order
    float rect[4] = {0, 0, 0, 0};          ///< the tab's content: x, y, width, height (window pixels)
};

/// The view and what was drawn of it as JSON (the state dump's "spectrum").
nlohmann::ordered_json spectrumJson(const SpectrumView&, const SpectrumPanelUi&);

/// A light's colour summary, cached per spectrum (a CCT search takes tens of milliseconds).
LightColour lightColour(const Scene&, int light);

}  // namespace lightlab::lab
