#pragma once
/// \file app_context.hpp
/// What the panels share during a frame: the state, the translator, fonts, images, the layout, and
/// the transient interaction state (drags). One per lab window.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/i18n/i18n.hpp"
#include "app/state/lab_state.hpp"
#include "app/ui/image_bank.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/ui/student_session.hpp"
#include "app/ui/style.hpp"
#include "app/views/cross_section.hpp"
#include "app/views/steps.hpp"
#include "app/views/view_overlays.hpp"
#include "lightlab/presets.hpp"

namespace lightlab::lab {

/// What fills the big area: the 3D view, the table of term images per variant, or the comparison.
enum class MainView { Scene3D, TermTable, Compare, StudentDifference };
enum class BottomTab { Terms, Table, Compare, StudentDifference, Light };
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

struct AppContext {
    LabState state;
    Translator tr;
    ui::Fonts fonts;
    ImageBank images;
    Layout layout;
    ViewGeometry view;
    MainView mainView = MainView::Scene3D;
    BottomTab bottomTab = BottomTab::Terms;
    bool bottomTabForced = false;  ///< select bottomTab in the tab bar on the next frame
    SideTab sideTab = SideTab::Steps;
    bool sideTabForced = false;
    ViewDrag drag;
    CrossSectionDrag crossDrag;
    /// Where the cross-section drew its handles this frame (window coordinates; for scripts and the dump).
    std::optional<ImVec2> crossLightHandle, crossEyeHandle, crossOrigin;
    FrameStats frames;
    double timeSeconds = 0;
    double lastChangeSeconds = -1;  ///< when the scene last changed (previews until still)
    std::uint64_t lastSeenLighting = 0, lastSeenGeometry = 0;
    std::uint64_t sceneGeneration = 1;  ///< +1 on every opened file (keys of variant images)
    int stepScrolledTo = -1;            ///< the step list follows the current step
    int addLightType = 0;               ///< the scene editor's "Add light" type
    bool followMouse = true;            ///< the inspector shows the hovered pixel (else the pinned one)
    bool requestQuit = false;
    bool showHelp = false;
    bool openFileDialog = false, saveFileDialog = false;
    std::string filePath;                            ///< the path field of the editor and the open/save dialogs
    std::vector<PresetInfo> presets;                 ///< `lightlab presets`, read once at start
    std::string scriptMessage;                       ///< the script runner's last error (also shown in the banner)
    double compareMaxDiff = 0, compareMeanDiff = 0;  ///< |A − B| of the last comparison (linear, all channels)
    bool compareReady = false;
    ui::GpuTexture diffTexture;
    std::uint64_t diffVersionA = 0, diffVersionB = 0;
    float diffGain = 0;
    PhotometryUi
        photometry;  ///< the Light tab and the 3D view's photometry overlays (docs/lab.md#goniometric-and-area-lights)
    StudentSession student;  ///< student mode (docs/exercises.md): the student's functions against core
    ViewOverlays overlays;   ///< vector fields, the side inset, arrow length, lobe comparison, difference stage

    bool interacting() const { return lastChangeSeconds >= 0 && timeSeconds - lastChangeSeconds < 0.25; }
    /// The pixel the inspector shows: the hovered one (when following the mouse), else the selected pin.
    const Pin* inspected() const;
    bool inspectingHover() const;
};

}  // namespace lightlab::lab
