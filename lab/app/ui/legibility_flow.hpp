#pragma once
/// \file legibility_flow.hpp
/// Legends that stay whole in narrow panels: colour swatches with labels, left to right, continuing
/// on the next line where the next one would pass the edge, and a note wrapped to the same width
/// (docs/lab.md#layout-and-legibility). The 3D view's and the cross-section's legends use it.
#include <vector>

#include <imgui.h>

namespace lightlab::lab::ui {

struct LegendEntry {
    ImU32 colour = 0;
    const char* label = "";
};

/// How a legend's swatch looks: a bar `length` long and 2 × `halfThickness` thick at `heightAt` of
/// the line, in a box `box` wide, then `labelGap` to the label; `itemGap` between entries.
struct LegendLook {
    float length = 18, halfThickness = 2, heightAt = 0.45f, box = 22, labelGap = 2, itemGap = 14;
};

/// The height the legend takes at `width` (for the view above it to make room).
float flowingLegendHeight(const std::vector<LegendEntry>&, const char* note, float width, const LegendLook&);
/// Draw it at the cursor, `width` wide, into the current window.
void drawFlowingLegend(const std::vector<LegendEntry>&, const char* note, float width, const LegendLook&);

}  // namespace lightlab::lab::ui
