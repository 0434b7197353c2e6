#pragma once
/// \file global_json.hpp
/// The `global` object that `lightlab shade --pixel` adds for a scene with `global`
/// (docs/design.md#shade-json, docs/global.md#shade).
#include <string>

#include "lightlab/global/pixel_estimate.hpp"
#include "lightlab/shade_json.hpp"

namespace lightlab::global {

/// The shade JSON of shadeResultToJson with a last key `global`: `samples`, `shadows`, `bounces`,
/// `visibility` (per light in file order, [0, 1]), `direct` (Σ_j diffuse_j + specular_j),
/// `direct_shadowed` (Σ_j V_j (diffuse_j + specular_j)), `indirect`, `indirect_std_error`,
/// `ambient_counted` (whether r_d ∘ I_a is part of `total`), `emission`, `total`, `total_std_error`.
std::string shadeJsonWithGlobal(const Scene&, const ShadeResult&, const ShadeOrigin&, const GlobalSettings&,
                                const GlobalPixel&);

}  // namespace lightlab::global
