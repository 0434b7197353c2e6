#pragma once
/// \file incident.hpp
/// What one light delivers at a surface point x: the direction l toward it and f_j (E9:
/// f_j = I_j · attenuation_j · spot_j). The handout's form: incidentTowardPosition declared only, its
/// code is in the prebuilt library (docs/grading.md#the-handout-without-core-source).
#include <limits>

#include "lightlab/color.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/skip_reason.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

template <class Real> struct IncidentT {
    Vec3T<Real> l{0, 0, 1};                                 ///< unit, from x toward the light
    Real distance = std::numeric_limits<Real>::infinity();  ///< from x to the light; ∞ for a directional light
    Real attenuation = 1;    ///< 1 / (kc + kl d + kq d²); 1 for lights without attenuation
    Real emission = 1;       ///< the light's directional factor: spot cos^n α, goniometric table value; 1 otherwise
    Real cosAlpha = 1;       ///< spot and goniometric: cosine between the light's axis and −l
    ColorT<Real> delivered;  ///< f_j = I · attenuation · emission
    SkipReason skipped = SkipReason::None;  ///< set when the light delivers nothing here, and why
};

/// The part every positioned light shares: l toward `position`, the distance and the attenuation
/// (delivered is left black for the light to fill in). A light on the point itself has no l: it is
/// marked LightAtSurfacePoint with distance 0.
template <class Real>
IncidentT<Real> incidentTowardPosition(const Point3& position, const Attenuation& attenuation, const Vec3T<Real>& x);

}  // namespace lightlab
