#pragma once
/// \file style.hpp
/// The lab's look: one colour per vector, the same in the 3D view, the 2D cross-section, the
/// legend and the inspector; the fonts (normal and large for presentation mode).
#include <imgui.h>

#include "app/views/explain_tags.hpp"

namespace lightlab::lab::ui {

/// n white, e sky blue, l amber, r pink, h green (colour-blind safe enough and distinct on black).
ImU32 vectorColor(VectorTag, float alpha = 1.0f);
ImVec4 vectorColorVec4(VectorTag);
/// Colours of the lobe plot.
ImU32 diffuseLobeColor();
ImU32 specularLobeColor();
ImU32 totalLobeColor();
ImU32 highlightColor();  ///< the step-through's highlight (formula background, thick arrows)

struct Fonts {
    ImFont* normal = nullptr;
    ImFont* mono = nullptr;
    ImFont* medium = nullptr;  ///< presentation mode's running text
    ImFont* large = nullptr;
    ImFont* largeMono = nullptr;
    bool hasUnicode = false;  ///< false when no TTF was found and ImGui's built-in font is used
};
/// Load DejaVu Sans (Latin, Greek, math symbols) at normal and large size into the atlas.
Fonts loadFonts(ImGuiIO&);
void applyStyle();

}  // namespace lightlab::lab::ui
