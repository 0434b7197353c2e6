#pragma once
/// \file lab_state.hpp
/// Everything the lab shows, as plain data: the scene being edited, the pinned pixels, the step of
/// the step-through, the switches. Panels read and write it directly (the ImGui way: widgets edit the
/// structs, no synchronised copies); they report what they changed through Revisions so that only the
/// images that depend on it are rendered again.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/i18n/i18n.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::lab {

/// A pinned (or hovered) pixel of the scene's image (scene.width × scene.height, as `lightlab shade
/// --pixel`) and what the camera saw there when it was pinned. The surface point stays fixed when the
/// camera moves, so orbiting shows how e (and the highlight) changes at that point.
struct Pin {
    int px = 0, py = 0;
    PixelHit hit;
};

/// Which parts of the scene changed; each image remembers the revisions it was made from.
struct Revisions {
    std::uint64_t lighting = 1;  ///< lights, material, model, display, ambient: re-shade
    std::uint64_t geometry = 1;  ///< camera or objects: trace the hit buffer again (and re-shade)
    void lightingChanged() { ++lighting; }
    void geometryChanged() {
        ++geometry;
        ++lighting;
    }
};

enum class CrossSectionPlane { NormalEye, NormalLight };

/// The two sides of the comparison: -1 is the scene as edited now, k ≥ 0 the scene's variant k.
struct CompareSelection {
    int a = -1, b = 0;
    float gain = 2;  ///< the difference image shows gain · |A − B|
};

struct LabState {
    // The scene.
    Scene scene;             ///< what is shown and edited
    Scene loaded;            ///< as loaded (Reset camera / Reset scene go back to it)
    std::string presetName;  ///< "" when opened from a file
    std::string scenePath;
    int variant = -1;  ///< the variant shown in the 3D view (-1: the file's base scene)
    Revisions revisions;

    // Inspection.
    std::vector<Pin> pins;
    int selectedPin = -1;
    std::optional<Pin> hover;  ///< the pixel under the mouse in the 3D view, if on a surface
    int step = 0;              ///< index into the step-through of the selected pin
    int selectedLight = 0;     ///< the scene editor's and the cross-section's light

    // View switches.
    bool falseColour = false;   ///< mark channels above 1 before the display step
    bool presentation = false;  ///< large fonts, panels hidden, arrow keys step through presets
    bool showArrows = true;     ///< n, e, l, r, h at the hovered / pinned point
    CrossSectionPlane plane = CrossSectionPlane::NormalLight;  ///< n, l: l, r and the lobe's peak lie in it
    bool lobeAllLights = false;  ///< the polar plot sums every light instead of the selected one
    CompareSelection compare;

    // Messages.
    std::string error;   ///< the last error (shown in a banner until dismissed)
    std::string status;  ///< the last success message ("saved ...")

    const Pin* selected() const {
        return selectedPin >= 0 && selectedPin < int(pins.size()) ? &pins[std::size_t(selectedPin)] : nullptr;
    }
};

}  // namespace lightlab::lab
