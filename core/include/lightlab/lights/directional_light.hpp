#pragma once
/// \file directional_light.hpp
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Directional light (E4): every point of space is lit from the same direction, e.g. by the sun.
/// No position, no attenuation.
struct DirectionalLight {
    Vec3 direction{0, 0, 1};   ///< unit, pointing TOWARD the light: this is l itself
    Color intensity{1, 1, 1};  ///< I, linear RGB
};

template <class Real> IncidentT<Real> incidentAt(const DirectionalLight&, const Vec3T<Real>& x);

}  // namespace lightlab
