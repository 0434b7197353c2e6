#pragma once
/// \file spot_light.hpp
#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Spot light (E7): I(α) = 0 if cos α < cos Θ, else I0 · cos^n α,
/// α the angle between the cone axis and the direction from the light to the point.
struct SpotLight {
    Point3 position{0, 0, 0};
    Vec3 axis{0, 0, -1};       ///< unit, the direction the light shines
    double cutoffDeg = 30;     ///< Θ in (0°, 180°]; 180° lights every direction
    double exponent = 1;       ///< n ≥ 0; 0 gives a hard-edged cone of constant intensity
    Color intensity{1, 1, 1};  ///< I0, linear RGB
    Attenuation attenuation;   ///< [kc, kl, kq]
};

/// What the light delivers at x (E9).
template <class Real> IncidentT<Real> incidentAt(const SpotLight&, const Vec3T<Real>& x);
/// Its total flux Φ = 2π I0 (1 − cos^(n+1) Θ) / (n + 1) for Θ ≤ 90° (E23; lights/spot_light.cpp has
/// the cases Θ > 90° and n = 0).
Color emittedFlux(const SpotLight&);

}  // namespace lightlab
