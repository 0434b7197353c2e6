#pragma once
/// \file scene_edits.hpp
/// Edits of the scene that the editor and scripts share: a new light of each type, with values that
/// make it visible in the current view.
#include <optional>
#include <string_view>

#include "lightlab/scene.hpp"

namespace lightlab::lab {

enum class LightType { Point, Directional, Spot, Goniometric, Area };
std::optional<LightType> parseLightType(std::string_view);  ///< the scene file's names: "point", ...

/// A light of the type, above and in front of the camera's target, aimed at it, named "<type>N".
Light newLight(LightType, const Scene&);

}  // namespace lightlab::lab
