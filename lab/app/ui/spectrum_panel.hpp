#pragma once
/// \file spectrum_panel.hpp
/// Images panel, tab "Spectrum" (scenes with spectra only, docs/spectral.md#in-the-lab): for the pinned
/// pixel each light's Î_j(λ), the object's r_d(λ), r_s(λ) and their products with each light, the
/// colour-matching functions, the pixel's XYZ and linear sRGB beside the RGB model's, and each
/// light's x, y, CCT, Ra and R1-R14. Data: app/views/spectrum_view.hpp.
#include <imgui.h>

#include "app/ui/app_context.hpp"

namespace lightlab::lab::ui {

/// Writes what it drew into the view state (SpectrumPanelUi: for the state dump).
void drawSpectrumTab(const LabState&, ViewState&, const Services&, ImVec2 size);

}  // namespace lightlab::lab::ui
