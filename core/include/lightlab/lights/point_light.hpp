#pragma once
/// \file point_light.hpp
#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Point light (seed: "Punktlichtquelle: strahlt in alle Richtungen gleichmäßig ab"; position and I(λ)).
struct PointLight {
    Point3 position{0, 0, 0};
    Color intensity{1, 1, 1};   ///< I, linear RGB
    Attenuation attenuation;    ///< [kc, kl, kq]; default [1, 0, 0]: no falloff
};

template <class Real> IncidentT<Real> incidentAt(const PointLight&, const Vec3T<Real>& x);

}  // namespace lightlab
