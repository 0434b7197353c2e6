#pragma once
/// \file spot_plot.hpp
/// The Light tab for a spot light: its falloff cos^n α against α with the cutoff Θ (E7), and the
/// pinned point's α marked on it (app/views/light_plots.hpp computes the curve from core).
#include "app/ui/app_context.hpp"

namespace lightlab::lab::ui {

void drawSpotPart(AppContext&, int light, ImVec2 size);

}  // namespace lightlab::lab::ui
