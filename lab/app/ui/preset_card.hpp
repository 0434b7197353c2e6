#pragma once
/// \file preset_card.hpp
/// The preset's card at the top of the big area, in both layouts: what the preset is for and what to
/// look at (its description); in presentation mode also its title (n/N, the variant) and the key
/// hints. The views are laid out below it, so it never covers a pixel of them
/// (docs/lab.md#layout-and-legibility).
#include "app/ui/app_context.hpp"

namespace lightlab::lab::ui {

/// Draw the card into the current window at the top of `area`; returns the height it took (0 when
/// there is nothing to show).
/// Records the key hints' size in the view state (for the state dump).
float drawPresetCard(const LabState&, ViewState&, const Services&, const Rect& area);

/// The height presentation mode keeps free at the bottom of the window for the formula (the
/// formula window's height of the last frame, plus its margin); 0 outside the 3D view.
float presentationFormulaHeight(const LabState&, const ViewState&);

}  // namespace lightlab::lab::ui
