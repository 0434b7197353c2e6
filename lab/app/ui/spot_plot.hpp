#pragma once
/// \file spot_plot.hpp
/// The Light tab for a spot light: its falloff cos^n α against α with the cutoff Θ (E7), and the
/// pinned point's α marked on it (app/views/light_plots.hpp computes the curve from core).
#include "app/ui/app_context.hpp"

namespace lightlab::lab::ui {

/// Writes what it drew (the axes, the pin's mark) into the view state, for the state dump.
void drawSpotPart(const LabState&, ViewState&, const Services&, int light, ImVec2 size);

}  // namespace lightlab::lab::ui
