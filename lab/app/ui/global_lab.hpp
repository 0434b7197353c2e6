#pragma once
/// \file global_lab.hpp
/// The lab beyond the local model (docs/global.md, docs/lab.md#beyond-the-local-model): the 3D view's
/// switch, the progressive global images of the 3D view and of the comparison, the pinned pixel's
/// visibility and indirect light, and the fitted ambient term. Every value comes from core's
/// lightlab/global API; this file only decides what to ask for and when.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/state/lab_state.hpp"
#include "app/ui/gpu_texture.hpp"
#include "app/views/arrow_layout.hpp"
#include "app/views/global_image.hpp"
#include "lightlab/global/ambient_fit.hpp"
#include "lightlab/global/pixel_estimate.hpp"

namespace lightlab::lab {

struct AppContext;
struct Rect;
struct ViewState;
struct Step;

/// One global image the panels asked for this frame, with its texture.
struct GlobalManagedImage {
    GlobalImage image;
    ui::GpuTexture texture;
    GlobalRequest request;
    bool requested = false;
};

/// The inspected pixel's estimate beyond the local model (core's estimatePixel).
struct GlobalPixelShown {
    int px = -1, py = -1;
    std::uint64_t key = 0;
    global::GlobalPixel value;
};

struct GlobalLab {
    bool on = false;                     ///< the 3D view's "beyond the local model" switch
    std::uint64_t openedGeneration = 0;  ///< the file the switch was last set for (on for a scene with `global`)
    /// Passes of a finished image (screenshots, the state dump; refinement stops there too); 0: the
    /// scene's `passes`, as `lightlab render` renders it.
    int completePasses = 0;
    int pixelSamples = 1024;  ///< paths for the inspected pixel's estimate
    std::map<std::string, GlobalManagedImage> images;
    std::optional<GlobalPixelShown> pixel;
    std::optional<global::AmbientFit> fit;  ///< of the 3D view's global image against the local model
    std::uint64_t fitVersion = 0;           ///< the image version the fit was made from
    // The comparison beyond the local model: its difference image.
    ui::GpuTexture diffTexture;
    std::uint64_t diffVersionA = 0, diffVersionB = 0;
    float diffGain = 0;
    bool comparing = false;  ///< the comparison has a side beyond the local model this frame
};

namespace ui {
/// The switch after the 3D view's overlay switches, or on a line of its own below them where the
/// line (`lineWidth` wide) is too short; the extra height the view then needs below its legend.
void drawGlobalSwitch(AppContext&, float lineWidth);
float globalSwitchExtraHeight(const AppContext&, float lineWidth);
/// With the switch on: the global image over the 3D view's image and its caption. Returns whether
/// it drew (false: the local image stays).
bool drawGlobalView(AppContext&, const Rect& image);
/// Over the global image: its passes, standard error and fitted ambient (inside the view's clip).
void drawGlobalCaption(AppContext&, const Rect& image, std::vector<ScreenBox>& taken);
/// The step-through's steps beyond the local model for the shown pixel, appended (views/global_steps.hpp).
void addGlobalSteps(const LabState&, const ViewState&, const Translator&, std::vector<Step>&);
/// The comparison when one of its sides is beyond the local model: A, B and |A − B| with their
/// figures. Returns false (and draws nothing) when both sides are local.
bool drawGlobalComparison(AppContext&, ImVec2 box, int width, int height);
/// After the frame's UI: render the requested global images within the budget (or to completion),
/// the inspected pixel's estimate, the fitted ambient and the comparison's difference image.
void processGlobal(AppContext&, bool interacting, double budgetMs, bool complete);
/// The inspector's rows beyond the local model for the inspected pixel (Values tab).
void drawGlobalValues(const AppContext&);
/// The state dump's "global" object (docs/lab.md#beyond-the-local-model).
nlohmann::ordered_json globalDump(const AppContext&);
/// The script action "global": {"on": bool, "passes": int, "pixel_samples": int}.
void globalAction(AppContext&, const nlohmann::json& args);
}  // namespace ui

}  // namespace lightlab::lab
