#pragma once
/// \file material.hpp
#include "lightlab/color.hpp"

namespace lightlab {

/// Surface reflectance of the lecture's model (seed: I = r_d I_a + Σ (r_d cos φ + r_s cos^p Θ) I_j).
struct Material {
    Color diffuse{0.8, 0.8, 0.8};   ///< r_d, the diffuse colour (also reflects the ambient light)
    Color specular{0, 0, 0};        ///< r_s, the specular colour
    double shininess = 32;          ///< p for Phong, q for Blinn-Phong ("Glanzzahl", no unit), ≥ 0
};

}  // namespace lightlab
