#pragma once
/// \file view3d_overlays.hpp
/// What the 3D view draws besides the pinned point's arrows: the vector field of l, e, h (and r) on a
/// grid of surface points (app/views/vector_field.hpp), the pinned point seen from the side in an
/// inset of its own (app/views/inset_view.hpp), and the switches of both.
#include <optional>
#include <vector>

#include "app/ui/app_context.hpp"
#include "app/views/arrow_layout.hpp"
#include "app/views/steps.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::lab::ui {

/// World length of the arrows at x: a fixed share (16 %) of the visible height there.
double arrowWorldLength(const Camera&, const Point3& x);

/// l, e, h (r if switched on) of the selected light at every grid point; thin, without labels.
void drawVectorField(ImDrawList*, AppContext&);
/// Where the inset goes: the first of the image's corners (top right, top left, bottom right, bottom
/// left) clear of `taken` (marks, names, the pinned point's arrows); where the image is too small for
/// it or no corner is free, beside the image in the view's margin (right, then left: presentation
/// mode at 1024×768 leaves wide margins beside a small picture), larger there; nullopt when neither
/// fits (then it folds away: the switch stays, and the dump says so).
std::optional<ScreenBox> pinInsetBox(const Rect& image, const Rect& view, const std::vector<ScreenBox>& taken);
/// The inset in `box`: n, e, l, r, h of the pinned point seen from the side; dragging inside it turns
/// its view (not the scene's camera).
void drawPinInset(ImDrawList*, AppContext&, const ShadeResult&, const ScreenBox& box);
/// What the local model leaves out and why the ambient term exists: while the step-through is at the
/// ambient step, and while the pin lies on a plane (a floor lit without a shadow). In the first corner
/// of the image clear of `taken`; where none is, folded to a short "(?)" line whose tooltip says it all.
void drawLocalModelNote(ImDrawList*, AppContext&, const Step*, const Rect& image, const std::vector<ScreenBox>& taken);
/// The switches under the 3D view: vector field, inset, arrow length.
void drawOverlaySwitches(AppContext&);
/// The width drawOverlaySwitches takes on its line, the space after it included.
float overlaySwitchesWidth(const AppContext&);

}  // namespace lightlab::lab::ui
