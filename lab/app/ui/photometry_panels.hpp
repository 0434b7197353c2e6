#pragma once
/// \file photometry_panels.hpp
/// The lab's views of goniometric and area lights (docs/lab.md#goniometric-and-area-lights; data in
/// app/ui/photometry_view.hpp).
#include "app/ui/app_context.hpp"

namespace lightlab::lab::ui {

/// Images panel, tab "Light": the goniometric light's polar diagram (two C-plane pairs, candela
/// rings), its photometric solid (orbitable) and its lumens; for an area light the pinned pixel's
/// samples and core's closed form next to the estimate. photometry_panel.cpp.
void drawLightTab(LabState&, ViewState&, const Services&, ImVec2 size);

/// 3D view overlays: the photometric solid as a wireframe around the shown goniometric light (while
/// the Light tab is open) and, for the selected pin, the sample points on every area light with the
/// weight each adds to the diffuse estimate. area_samples.cpp.
void drawPhotometryOverlays(ImDrawList*, AppContext&);

}  // namespace lightlab::lab::ui
