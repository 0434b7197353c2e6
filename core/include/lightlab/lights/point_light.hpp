#pragma once
/// \file point_light.hpp
#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Point light (E3): emits the same intensity I in every direction from its position.
struct PointLight {
    Point3 position{0, 0, 0};
    Color intensity{1, 1, 1};  ///< I, linear RGB
    Attenuation attenuation;   ///< [kc, kl, kq]; default [1, 0, 0]: no falloff
};

/// What the light delivers at x (E9).
template <class Real> IncidentT<Real> incidentAt(const PointLight&, const Vec3T<Real>& x);
/// Its total flux Φ = 4π I (E23).
Color emittedFlux(const PointLight&);

}  // namespace lightlab
