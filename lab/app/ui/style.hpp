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

/// Presentation mode's fonts at one zoom: running text and labels, the formula, the title.
struct ZoomedFonts {
    ImFont* text = nullptr;
    ImFont* mono = nullptr;
    ImFont* title = nullptr;
};

struct Fonts {
    ImFont* normal = nullptr;
    ImFont* mono = nullptr;
    /// Presentation mode's fonts at the zoom of the current display (useZoom chooses them each frame).
    ImFont* medium = nullptr;  ///< running text, and the labels over the 3D view
    ImFont* large = nullptr;   ///< the title
    ImFont* largeMono = nullptr;
    ZoomedFonts zoomSmall, zoomLarge;  ///< kZoomSmall and kZoomLarge times the normal sizes
    float zoom = 1;                    ///< the zoom medium/large/largeMono are at
    bool hasUnicode = false;           ///< false when no TTF was found and ImGui's built-in font is used
    /// Choose presentation mode's fonts for a display (presentationZoom).
    void useZoom(ImVec2 display);
};

/// Presentation mode's zoom: text, labels and the formula at kZoomLarge times their normal size on
/// displays of 850 rows and more (1600×900: readable from the back of a room), kZoomSmall below,
/// where twice the size would leave the 3D view too little room (docs/lab.md#presets-and-presentation-mode).
inline constexpr float kZoomSmall = 1.5f, kZoomLarge = 2.0f;
float presentationZoom(ImVec2 display);

/// Load DejaVu Sans (Latin, Greek, math symbols) at the normal and the zoomed sizes into the atlas.
Fonts loadFonts(ImGuiIO&);
void applyStyle();

}  // namespace lightlab::lab::ui
