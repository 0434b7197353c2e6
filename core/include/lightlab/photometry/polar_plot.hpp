#pragma once
/// \file polar_plot.hpp
/// Data for the lab's pictures of a goniometric light's distribution (no drawing here: core has no UI).
///  - the polar diagram of a vertical section, as on a luminaire's data sheet: the intensity in the
///    plane through the axis that contains the C-plane φ (drawn on one side) and φ + 180° (the other);
///  - a 3D "photometric solid": the surface r(ω) = I(ω) ω over the sphere of directions.
#include <vector>

#include "lightlab/lights/goniometric_light.hpp"

namespace lightlab {

struct PolarPoint {
    double angleDeg = 0;  ///< signed angle from the axis in the section plane: θ on the φ side, −θ on the φ + 180° side
    double intensity = 0;  ///< I in the table's units (cd for an IES file), before the light's colour/scale
    /// The point of the polar diagram, axis pointing down the page as on data sheets:
    /// x = I sin(angle) (right: the φ side), y = −I cos(angle).
    double x() const;
    double y() const;
};

struct PolarSection {
    double phiDeg = 0;               ///< the C-plane on the right-hand side
    std::vector<PolarPoint> points;  ///< angle from −180° to 180° in equal steps (a closed curve)
    double maxIntensity = 0;         ///< for the diagram's scale rings
};

/// The vertical section through the light's axis containing the planes φ and φ + 180° (light-frame φ),
/// sampled at `steps` + 1 angles from −180° to 180° through GoniometricTable::sample (the renderer's values).
PolarSection polarSection(const GoniometricTable&, double phiDeg, int steps = 360);

struct DistributionMesh {
    int thetaSteps = 0, phiSteps = 0;  ///< vertices: (thetaSteps + 1) × (phiSteps + 1), θ-major
    std::vector<Vec3> directions;      ///< unit, in the light's frame (x = phi_zero, y = axis × phi_zero, z = axis)
    std::vector<double> intensity;     ///< I at each direction
    std::vector<Vec3> points;          ///< I · direction (the photometric solid), in the light's frame
    double maxIntensity = 0;
    /// Vertex index of (iTheta, iPhi).
    int index(int iTheta, int iPhi) const { return iTheta * (phiSteps + 1) + iPhi; }
};

/// The photometric solid on a θ × φ grid (θ 0…180°, φ 0…360°); triangles (i, j), (i+1, j), (i+1, j+1), (i, j+1).
DistributionMesh distributionMesh(const GoniometricTable&, int thetaSteps = 36, int phiSteps = 72);

/// A light-frame vector (x along phi_zero, y along axis × phi_zero, z along the axis) in world coordinates.
Vec3 lightFrameToWorld(const GoniometricLight&, const Vec3& local);

}  // namespace lightlab
