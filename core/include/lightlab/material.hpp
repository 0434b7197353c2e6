#pragma once
/// \file material.hpp
#include "lightlab/color.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"

namespace lightlab {

/// Surface reflectance of the lecture's model (E16: I = r_d ∘ I_a + Σ_j f_j ∘ (r_d max(0, n·l_j) + r_s S_j)).
struct Material {
    Color diffuse{0.8, 0.8, 0.8};  ///< r_d, the diffuse colour (also reflects the ambient light)
    Color specular{0, 0, 0};       ///< r_s, the specular colour
    double shininess = 32;         ///< p for Phong, q for Blinn-Phong ("Glanzzahl", no unit), ≥ 0
    /// r_d(λ), r_s(λ) of a scene with spectra (E34); none: the grey `diffuse` / `specular` as a constant.
    SceneSpectrumPtr diffuseSpectrum, specularSpectrum;
};

}  // namespace lightlab
