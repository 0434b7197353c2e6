#pragma once
/// \file app_context.hpp
/// What the panels share during a frame, split by lifetime: the document (LabState), the services,
/// the view choices, the interaction of this frame and gesture, the images derived from the document.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/i18n/i18n.hpp"
#include "app/state/lab_state.hpp"
#include "app/ui/global_lab.hpp"
#include "app/ui/image_bank.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/ui/student_session.hpp"
#include "app/ui/style.hpp"
#include "app/views/cross_section.hpp"
#include "app/views/spectrum_view.hpp"
#include "app/views/steps.hpp"
#include "app/views/view_overlays.hpp"
#include "lightlab/presets.hpp"

namespace lightlab::lab {

/// What fills the big area: the 3D view, the table of term images per variant, or the comparison.
enum class MainView { Scene3D, TermTable, Compare, StudentDifference };
enum class BottomTab { Terms, Table, Compare, StudentDifference, Light, Spectrum };
enum class SideTab { Steps, Values, Pins, Editor, Student };

struct Rect {
    ImVec2 min{0, 0}, size{0, 0};
    ImVec2 max() const { return {min.x + size.x, min.y + size.y}; }
    bool contains(ImVec2 p) const {
        return p.x >= min.x && p.y >= min.y && p.x < min.x + size.x && p.y < min.y + size.y;
    }
};

struct Layout {
    float menuHeight = 0;
    Rect mainArea, bottomLeft, inspector, crossSection;
};
/// The fixed layout of the window (deterministic, so tests can click at known places).
Layout computeLayout(ImVec2 display, float menuHeight, bool presentation);

/// Where the 3D view put its image this frame (window coordinates) and at which resolution.
struct ViewGeometry {
    Rect image;
    int renderWidth = 0, renderHeight = 0;
    bool valid() const { return renderWidth > 0 && renderHeight > 0; }
};

struct ViewDrag {
    enum class Kind { None, Pending, Orbit, Light } kind = Kind::None;
    int light = -1;
    ImVec2 start{0, 0}, last{0, 0};
    bool addPin = false;
};

struct CrossSectionDrag {
    enum class Kind { None, Light, Eye } kind = Kind::None;
    PlaneFrame frame;     // frozen while dragging, so the plane does not turn under the mouse
    double out = 0;       // the dragged direction's out-of-plane component, kept
    double distance = 0;  // the light's (or eye's) distance from x, kept
};

/// Frame times for the status line and the state dump.
struct FrameStats {
    std::deque<double> recentMs;    ///< the last 120 frames
    std::vector<double> sessionMs;  ///< since the last reset (script: reset_frame_stats)
    /// Where the time of the session's frames went: building the UI, rendering images, drawing + swap.
    double sessionUiMs = 0, sessionImagesMs = 0, sessionDrawMs = 0;
    void reset() {
        sessionMs.clear();
        sessionUiMs = sessionImagesMs = sessionDrawMs = 0;
    }
    /// What a frame costs besides rendering images (UI, drawing, swap): a moving average.
    double overheadMs = 8;
    void learnOverhead(double ms) { overheadMs = 0.8 * overheadMs + 0.2 * ms; }
    void add(double ms);
    double averageMs() const;
    double medianMs() const;  ///< of the recent frames (what the status line shows: robust to one slow frame)
    double lastMs() const { return recentMs.empty() ? 0 : recentMs.back(); }
};

// What the panels share, split by how long it lives (docs/design.md#lab, with the table of which
// panel takes which part). A panel takes the parts it uses: the document (LabState) and one or more
// of these; only what uses every part takes the whole AppContext.

/// Made once when the lab starts and independent of the scene: the translator, fonts, the preset
/// list, the student library's session, the frame statistics, the script runner's last message.
struct Services {
    Translator tr;
    ui::Fonts fonts;
    std::vector<PresetInfo> presets;  ///< `lightlab presets`, read once at start
    StudentSession student;           ///< student mode (docs/exercises.md): the student's functions against core
    FrameStats frames;
    std::string scriptMessage;  ///< the script runner's last error (also shown in the banner)
};

/// What the user chose to see, for as long as the window is open: the main view, the tabs, the
/// inspector's follow-the-mouse switch, the dialogs, the Light tab's settings.
struct ViewState {
    MainView mainView = MainView::Scene3D;
    BottomTab bottomTab = BottomTab::Terms;
    bool bottomTabForced = false;  ///< select bottomTab in the tab bar on the next frame
    SideTab sideTab = SideTab::Steps;
    bool sideTabForced = false;
    bool followMouse = true;  ///< every panel shows the hovered pixel (else the pinned one)
    bool showHelp = false;
    bool openFileDialog = false, saveFileDialog = false;
    std::string filePath;     ///< the path field of the editor and the open/save dialogs
    int addLightType = 0;     ///< the scene editor's "Add light" type
    int stepScrolledTo = -1;  ///< the step list follows the current step
    PhotometryUi
        photometry;  ///< the Light tab and the 3D view's photometry overlays (docs/lab.md#goniometric-and-area-lights)
    SpectrumPanelUi spectrum;  ///< what the Spectrum tab drew (docs/spectral.md#in-the-lab)
    ViewOverlays overlays;     ///< vector fields, the side inset, arrow length, lobe comparison, difference stage
    GlobalLab global;          ///< beyond the local model: the switch, its images and estimates (global_lab.hpp)
};

/// This frame's and this gesture's: the layout, where the 3D view and the cross-section's handles
/// were drawn, the drags under way, the clock that tells a still scene from one being changed.
struct Interaction {
    Layout layout;
    ViewGeometry view;
    ViewDrag drag;
    CrossSectionDrag crossDrag;
    /// Where the cross-section drew its handles this frame (window coordinates; for scripts and the dump).
    std::optional<ImVec2> crossLightHandle, crossEyeHandle, crossOrigin;
    double timeSeconds = 0;
    double lastChangeSeconds = -1;  ///< when the scene last changed (previews until still)
    std::uint64_t lastSeenLighting = 0, lastSeenGeometry = 0;
    bool requestQuit = false;
    bool interacting() const { return lastChangeSeconds >= 0 && timeSeconds - lastChangeSeconds < 0.25; }
};

/// Made from the document and made again when it changes: the images and the comparison's
/// difference image with its figures.
struct DerivedImages {
    ImageBank images;
    std::uint64_t sceneGeneration = 1;               ///< +1 on every opened file (keys of variant images)
    double compareMaxDiff = 0, compareMeanDiff = 0;  ///< |A − B| of the last comparison (linear, all channels)
    bool compareReady = false;
    ui::GpuTexture diffTexture;
    std::uint64_t diffVersionA = 0, diffVersionB = 0;
    float diffGain = 0;
};

/// The pixel every panel shows (formula, steps, values, cross-section, presentation, state dump):
/// the hovered one (when following the mouse), else the selected pin.
const Pin* inspectedPin(const LabState&, const ViewState&);
bool inspectingHover(const LabState&, const ViewState&);
/// Which pixel that is, in words: "Under the mouse: pixel (12, 34)" / "Pin #1: pixel (12, 34)".
std::string inspectedCaption(const LabState&, const ViewState&, const Translator&);

/// One per lab window: the document and the four parts above. Its parts are bases, so a panel that
/// takes `ViewState&` or `const Services&` is called with the context itself.
struct AppContext : Services, ViewState, Interaction, DerivedImages {
    LabState state;  ///< the document: the scene, pins, step, switches (lab_state.hpp)

    const Pin* inspected() const { return inspectedPin(state, *this); }
    bool inspectingHover() const { return lab::inspectingHover(state, *this); }
    std::string inspectedCaption() const { return lab::inspectedCaption(state, *this, tr); }
    /// How much larger the views draw their arrows, handles and pins: presentation mode's zoom (as its
    /// text), else 1 (docs/lab.md#presets-and-presentation-mode).
    float drawingScale() const { return state.presentation ? fonts.zoom : 1.0f; }
};

}  // namespace lightlab::lab
