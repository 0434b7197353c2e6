#pragma once
/// \file shade_json.hpp
/// ShadeResult as the JSON object of `lightlab shade` (docs/design.md#shade-json).
#include <string>

#include "lightlab/scene.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab {

/// Extra facts about where the point came from (pixel, object), printed alongside.
struct ShadeOrigin {
    int pixelX = -1, pixelY = -1;  ///< -1 when shaded with --at/--normal
    int object = -1;
};

/// Pretty-printed JSON with "x", "n", "e", "ambient", "total", "display", "lights" [...] and more.
std::string shadeResultToJson(const Scene&, const ShadeResult&, const ShadeOrigin&);

}  // namespace lightlab
