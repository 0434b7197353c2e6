#pragma once
/// \file views_dump.hpp
/// `views` in the state dump and the script action of the same name: the overlays of the 3D view and
/// the plots (vector field, side inset, arrow labels, lobe comparison, spot plot, goniometric table
/// marks, the comparison's difference stage) as numbers, so tests check what is drawn.
#include <nlohmann/json.hpp>

#include "app/ui/app_context.hpp"

namespace lightlab::lab {

nlohmann::ordered_json viewsDump(const AppContext&);

/// {"action": "views", "vector_field": bool, "field_grid": [columns, rows], "field_r": bool,
/// "arrow_scale": s, "inset": bool, "inset_orbit": [yaw°, pitch°], "lobe_comparison": bool,
/// "difference": "auto|displayed|linear"}. Throws std::invalid_argument for a bad value.
void viewsAction(AppContext&, const nlohmann::json& args);

}  // namespace lightlab::lab
