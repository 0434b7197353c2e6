#pragma once
/// \file view_overlays.hpp
/// The switches of what the 3D view and the plots draw on top of core's images (vector fields, the
/// side inset of the pinned point, arrow length, the lobe comparison, which difference the comparison
/// shows), and what was drawn this frame (for scripts and the state dump). UI-free.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace lightlab::lab {

/// Which |A − B| the comparison shows: after the display step (what the screen shows, E18/E19) or of
/// the linear values before it. Auto: after the display step where A and B differ only in that step.
enum class DifferenceStage { Auto, Displayed, Linear };
const char* differenceStageName(DifferenceStage);

/// A label drawn next to an arrowhead this frame (screen coordinates; for the dump and the tests).
struct DrawnLabel {
    std::string text;
    glm::vec2 tip{0, 0};             ///< the arrowhead
    glm::vec2 min{0, 0}, max{0, 0};  ///< the label's rectangle
};

/// Where the Light tab's spot plot put its marks this frame (screen coordinates).
struct SpotPlotDrawn {
    int light = -1;     ///< -1: no spot plot this frame
    float cutoffX = 0;  ///< the vertical line at α = Θ
    float pinX = 0;     ///< the pin's α (0 when no pin)
    bool pinMarked = false;
    glm::vec2 min{0, 0}, max{0, 0};  ///< the plot's frame
};

/// The sizes the 3D view drew its marks with this frame (pixels): presentation mode scales them with
/// its text (docs/lab.md#presets-and-presentation-mode).
struct DrawingSizes {
    float scale = 1;
    float arrowWidth = 0, arrowhead = 0;  ///< the pinned point's arrows (not the step's thick one)
    float handleRadius = 0;               ///< a light's marker
    float pinRing = 0;                    ///< an unselected pin's ring
    float labelPx = 0;                    ///< the type of the vectors' and lights' labels
    float keysPx = 0;                     ///< presentation mode's key hints (0 where not shown)
};

struct ViewOverlays {
    bool vectorField = false;  ///< l, e, h (and r) on a grid of surface points across the 3D view
    bool fieldShowsR = false;
    int fieldColumns = 10, fieldRows = 7;
    float arrowScale = 1.0f;                      ///< the arrows' length, relative to 16 % of the view's height
    bool inset = true;                            ///< the pinned point's vectors seen from the side
    double insetYawDeg = 90, insetPitchDeg = 10;  ///< the inset's own view, relative to the 3D camera
    bool lobeComparison = true;  ///< Phong (p) and Blinn-Phong (q = 4p) lobes together in the cross-section
    DifferenceStage difference = DifferenceStage::Auto;

    // What was drawn this frame.
    std::vector<DrawnLabel> pinLabels;  ///< the labels of the pinned point's arrows
    int fieldArrowsDrawn = 0;
    bool insetDrawn = false;
    glm::vec2 insetMin{0, 0}, insetMax{0, 0};
    DifferenceStage differenceShown = DifferenceStage::Linear;     ///< Displayed or Linear
    DifferenceStage differenceChoiceUsed = DifferenceStage::Auto;  ///< `difference` when the image was made
    bool localModelNote = false;    ///< the note on what the local model leaves out is shown
    bool localModelFolded = false;  ///< ... folded to one line (no free corner for all of it)
    int tableMarksDrawn = 0;        ///< goniometric table directions marked on the polar diagram
    SpotPlotDrawn spotPlot;
    DrawingSizes drawing;
};

}  // namespace lightlab::lab
