#pragma once
/// \file legibility_probe.hpp
/// The lab measures its own legibility (docs/lab.md#layout-and-legibility): after ImGui::Render() it reads the
/// glyph quads out of the frame's draw lists -- every text, whoever drew it (widgets, AddText,
/// labels over the 3D view) -- with the window behind each list, and the screen points of the pins and
/// the lights' handles, and hands them to findLegibilityFaults (app/views/legibility.hpp).
#include <nlohmann/json.hpp>

#include "app/ui/app_context.hpp"
#include "app/views/legibility.hpp"

namespace lightlab::lab::ui {

/// The faults of the frame last rendered (call between ImGui::Render() and the next NewFrame()).
LegibilityReport measureLegibility(const AppContext&);
/// The state dump's "legibility" object: counts, and every clipped, overlapping or covering item.
nlohmann::ordered_json legibilityJson(const LegibilityReport&);

}  // namespace lightlab::lab::ui
