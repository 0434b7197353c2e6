#pragma once
/// \file goniometric_light.hpp
#include <string>

#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/goniometric_table.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Goniometric light: a point source whose intensity in each direction comes from a table.
/// The frame: θ = 0 along `axis` (where the lamp points), φ = 0 toward `phiZero`, φ = 90° toward
/// axis × phiZero.
struct GoniometricLight {
    Point3 position{0, 0, 0};
    Vec3 axis{0, -1, 0};        ///< unit, θ = 0
    Vec3 phiZero{1, 0, 0};      ///< unit, perpendicular to axis, φ = 0
    Color intensity{1, 1, 1};   ///< colour and scale: I(θ, φ) = intensity · table(θ, φ)
    Attenuation attenuation;
    GoniometricTable table;
    std::string sourceFile;     ///< the IES file it was read from, if any
};

template <class Real> IncidentT<Real> incidentAt(const GoniometricLight&, const Vec3T<Real>& x);

}  // namespace lightlab
