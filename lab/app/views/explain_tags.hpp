#pragma once
/// \file explain_tags.hpp
/// What a step of the step-through points at: a vector (drawn thicker in the 3D and 2D views) and
/// terms of the formula (highlighted in the inspector). Shared by steps, formula and views.
#include <string_view>

namespace lightlab::lab {

/// The lab's vectors; each has one colour everywhere (ui/style.hpp).
enum class VectorTag { None, N, E, L, R, H };
std::string_view vectorName(VectorTag);  ///< "n", "e", "l", "r", "h", "" (stable ids for the dump)

/// The parts of the formula I = r_d∘I_a + Σ_j I_j·att_j·spot_j ∘ (r_d·max(0,n·l_j) + r_s·S_j).
enum class TermTag {
    None,
    Point,          ///< x and n
    Eye,            ///< e
    Ambient,        ///< r_d ∘ I_a
    Intensity,      ///< I_j
    Attenuation,    ///< att_j
    Spot,           ///< spot_j (or the goniometric table value)
    NDotL,          ///< max(0, n·l_j)
    Diffuse,        ///< r_d · max(0, n·l_j), times f_j
    SpecularBase,   ///< r_j·e or n·h_j (the vector r or h)
    SpecularPower,  ///< max(0, ·)^p
    Specular,       ///< r_s · S_j, times f_j
    Sum,            ///< I before the display step
    Display,        ///< the display step
};
std::string_view termName(TermTag);  ///< stable ids for the dump: "ambient", "n_dot_l", ...

}  // namespace lightlab::lab
