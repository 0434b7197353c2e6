#pragma once
/// \file ies_table.hpp
/// From an IES file to the goniometric light's table: multipliers applied, symmetric data unfolded
/// to the whole range, type C horizontal angles turned into the light frame's φ.
#include <string>

#include "lightlab/lights/goniometric_table.hpp"
#include "lightlab/photometry/ies_file.hpp"

namespace lightlab {

/// What the file's horizontal angles say about the luminaire's symmetry.
enum class IesSymmetry {
    Axial,         ///< type C, one horizontal angle: the same in every C-plane
    Quadrant,      ///< type C, 0–90°: symmetric about the C0–C180 and the C90–C270 planes
    BilateralC0,   ///< type C, 0–180°: symmetric about the C0–C180 plane
    BilateralC90,  ///< type C, 90–270°: symmetric about the C90–C270 plane
    None,          ///< type C 0–360°, or types A/B −90…90°: the data cover the whole range
    LateralAB,     ///< types A/B, 0–90°: symmetric about the vertical plane H = 0
};
IesSymmetry symmetryOf(const IesFile&);
/// "axially symmetric", "quadrant symmetric (0-90°)", ...
std::string describe(IesSymmetry);

/// The table of the file: candela × candelaScale() × tilt factor at `tiltDeg`, unfolded by symmetry.
/// Type C: θ is the vertical angle; φ = (360° − C) mod 360°, because LM-63 counts C counter-clockwise
/// seen from above the luminaire (looking along its axis), while the light's frame turns φ from
/// phi_zero toward axis × phi_zero (docs/photometry.md, "Orientation"). Types A and B keep their (V, H).
GoniometricTable goniometricTableFromIes(const IesFile&, double tiltDeg = 0,
                                         TableInterpolation = TableInterpolation::Bilinear);

}  // namespace lightlab
