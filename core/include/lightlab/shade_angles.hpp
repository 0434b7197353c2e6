#pragma once
/// \file shade_angles.hpp
/// The angles of one light's record in degrees, for people (the lab's inspector and step-through,
/// `lightlab shade`): computed from the vectors with atan2, not with acos of a cosine, which cannot
/// tell 0° from 1e-6° (docs/numerics.md, "Angles"). Shading itself never uses them.
#include "lightlab/shade_result.hpp"

namespace lightlab {

/// The angle between two vectors in degrees.
double degreesBetween(const Vec3& a, const Vec3& b);
/// φ_j, the angle of incidence between n and l_j: Lambert's cos φ_j = n·l_j (E11).
double incidenceAngleDeg(const ShadeResult&, const LightTermsT<double>&);
/// Θ_j of the specular power cos^p Θ_j: between r_j and e for Phong (E13), between n and h_j for
/// Blinn-Phong (E15).
double specularAngleDeg(const ShadeResult&, const LightTermsT<double>&);

}  // namespace lightlab
