#pragma once
/// \file panels.hpp
/// One function per panel or view (the ImGui way: the UI is a reflection of LabState, docs/design.md#lab).
#include <optional>
#include <string>

#include "app/ui/app_context.hpp"
#include "app/ui/value_rows.hpp"
#include "app/views/formula.hpp"
#include "app/views/steps.hpp"

namespace lightlab::lab::ui {

void drawMenuBar(AppContext&);                   ///< menu_bar.cpp: File, Presets, View, Language, Help, frame time
void drawMainArea(AppContext&);                  ///< main_area.cpp: 3D view, term table or comparison
void drawView3D(AppContext&, const Rect& area);  ///< view3d.cpp
/// term_images_panel.cpp: one image per term; hovering one inspects its pixel (the document's hover).
void drawTermImages(LabState&, DerivedImages&, const Services&, ImVec2 size);
/// term_images_panel.cpp: the table of term images per variant (the Phong table).
void drawTermTable(const LabState&, const ViewState&, DerivedImages&, const Services&, ImVec2 size);
void drawComparison(AppContext&, ImVec2 size);  ///< compare_panel.cpp
/// After the frame's renders: |A − B| of the comparison, once both sides are at full resolution.
void updateDifferenceImage(AppContext&);
void drawBottomPanel(AppContext&);  ///< main_area.cpp: tabs Terms | Table | Compare
void drawInspector(AppContext&);    ///< inspector_panel.cpp: formula + tabs
/// formula_view.cpp (fonts only).
void drawFormula(const Services&, const Formula&, const Step* highlight, bool large);
/// steps_panel.cpp: the step-through of the shown pixel; moves the document's step.
void drawStepsTab(LabState&, ViewState&, const Services&);
void drawValuesTab(const AppContext&);  ///< inspector_panel.cpp (student mode adds its column)
/// The inspector's value table. `second`: a second column matched by row key (student mode, docs/exercises.md).
void drawValueTable(const Services&, const std::vector<ValueRow>& rows, const std::vector<ValueRow>* second,
                    const char* secondTitle);
void drawPinsTab(LabState&, const Services&);  ///< steps_panel.cpp
/// scene_editor_panel.cpp: edits the document's scene; returns the path to open when Load was
/// pressed (opening a file changes every part of the lab: the caller does it with openFile).
std::optional<std::string> drawSceneEditor(LabState&, ViewState&, const Services&);
/// cross_section_panel.cpp: the plane through the shown point; its handles move the light or the camera.
void drawCrossSection(LabState&, ViewState&, Interaction&, const Services&);
/// presentation.cpp: the shown pixel's formula along the bottom, in presentation mode's type.
void drawPresentationOverlay(const LabState&, const ViewState&, const Services&);
/// main_area.cpp: the document's error message over the view, dismissable.
void drawErrorBanner(LabState&, const Services&, const Rect& area);
/// file_dialogs.cpp: Open and Save as (saving sets the document's status); returns the path to
/// open when Load was pressed (the caller opens it with openFile).
std::optional<std::string> drawFileDialogs(LabState&, ViewState&, const Services&);
void drawHelpWindow(ViewState&, const Services&);  ///< menu_bar.cpp: keys and mouse
void handleShortcuts(AppContext&);                 ///< shortcuts.cpp: preset keys, steps, presentation

/// The steps of the pixel every panel shows (inspectedPin(); rebuilt each frame, cheap).
std::vector<Step> currentSteps(const LabState&, const ViewState&, const Translator&);
std::vector<Step> currentSteps(const AppContext&);
/// The step the step-through is at, or nullptr when no pixel is shown.
const Step* currentStep(const LabState&, const std::vector<Step>&);
const Step* currentStep(const AppContext&, const std::vector<Step>&);

}  // namespace lightlab::lab::ui
