#pragma once
/// \file inspection.hpp
/// What the inspector shows for a pin: core's explained double path at the pinned surface point,
/// plus the angles for people (core's, from the vectors). No lighting is computed here.
#include <optional>
#include <string>

#include "app/state/lab_state.hpp"
#include "lightlab/shade_angles.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::lab {

using LightTerms = LightTermsT<double>;

/// The surface point of a pin with its object's material (nullopt for the background).
std::optional<SurfacePointT<double>> surfacePointOf(const Scene&, const Pin&);
/// shadeExplained<double> at the pin (nullopt for the background or an object index out of range).
std::optional<ShadeResult> inspectPin(const Scene&, const Pin&);

/// The angle in degrees whose cosine is c (clamped to [-1, 1]).
double degreesFromCosine(double c);
/// φ, the angle of incidence between n and l (core's incidenceAngleDeg, E11).
double phiDegrees(const ShadeResult&, const LightTerms& terms);
/// Θ of cos^p Θ: between r and e (Phong) or, for Blinn-Phong, between n and h (core's specularAngleDeg).
double thetaDegrees(const ShadeResult&, const LightTerms& terms);

/// The Rec. 709 luminance of a linear colour (one number for plots; not part of the model).
double luminance(const Color&);

}  // namespace lightlab::lab
