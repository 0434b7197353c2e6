#pragma once
/// \file skip_reason.hpp
/// Why a term of the model was not computed (or is zero by the model's rules), for the inspector,
/// the step-through and `lightlab shade`.
#include <string_view>

namespace lightlab {

enum class SkipReason {
    None,
    LightBehindSurface,       ///< n·l ≤ 0: no diffuse, no specular (E13, E15: no specular from behind)
    OutsideSpotCone,          ///< cos α < cos Θ: the spot delivers nothing here
    OutsideGoniometricTable,  ///< the direction lies outside the table's angles: I = 0
    LightAtSurfacePoint,      ///< the light sits on the shaded point: l has no direction
    LightDisabled,            ///< switched off in the lab
    ZeroIntensity,            ///< the light delivers I = 0 here
    LambertModel,             ///< specular only: the model is Lambert
    ZeroSpecularColor,        ///< specular only: r_s = 0
    AreaLightFacingAway,      ///< a one-sided area light whose front does not face the point
};

/// Stable identifier (JSON, translation keys): "light_behind_surface", ...
std::string_view skipReasonId(SkipReason);
/// One English sentence for the inspector and the CLI.
std::string_view skipReasonSentence(SkipReason);

}  // namespace lightlab
