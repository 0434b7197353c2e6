#pragma once
/// \file goniometric_light.hpp
#include <string>

#include "lightlab/lighting_terms.hpp"
#include "lightlab/lights/goniometric_table.hpp"
#include "lightlab/lights/incident.hpp"

namespace lightlab {

/// Goniometric light: a point source whose intensity in each direction comes from a table, written
/// inline in the scene or read from an IES LM-63 file (photometry/ies_file.hpp).
/// The frame: θ = 0 along `axis` (where the lamp points), φ = 0 toward `phiZero`, φ = 90° toward
/// axis × phiZero. For an IES file the table holds candela, so with intensity [1, 1, 1] and
/// attenuation [0, 0, 1] (the inverse-square law, d in metres) f_j · cos θ is the illuminance in lux
/// (docs/photometry.md, "Units").
struct GoniometricLight {
    Point3 position{0, 0, 0};
    Vec3 axis{0, -1, 0};       ///< unit, θ = 0
    Vec3 phiZero{1, 0, 0};     ///< unit, perpendicular to axis, φ = 0
    Color intensity{1, 1, 1};  ///< colour and scale: I(θ, φ) = intensity · table(θ, φ)
    Attenuation attenuation;
    GoniometricTable table;
    std::string sourceFile;  ///< the IES file it was read from (resolved path), if any
    std::string iesPath;     ///< that file as the scene names it (relative to the scene file); "" for an inline table
    double tiltDeg = 0;      ///< the luminaire's tilt for an IES file's TILT data (0: as measured)
};

/// The direction of emission −l (l unit, from the lit point toward the light) in the light's frame
/// (E8): θ from the axis and φ around it from phiZero toward axis × phiZero, in degrees (φ in
/// [0°, 360°)), and cos θ. The table is read at (θ, φ).
struct EmissionAngles {
    double thetaDeg = 0, phiDeg = 0, cosTheta = 1;
};
EmissionAngles emissionAngles(const GoniometricLight&, const Vec3& l);

/// What the light delivers at x (E9): the table at the direction of emission (E8), attenuated (E6).
template <class Real> IncidentT<Real> incidentAt(const GoniometricLight&, const Vec3T<Real>& x);
/// Its total flux Φ = intensity · ∫ table(θ, φ) dω (E23, photometry/flux.hpp: exact for the interpolant).
Color emittedFlux(const GoniometricLight&);

}  // namespace lightlab
