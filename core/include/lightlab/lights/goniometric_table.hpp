#pragma once
/// \file goniometric_table.hpp
/// A table I(θ, φ) of relative intensities, read between its entries by interpolation (E8).
#include <string_view>
#include <vector>

namespace lightlab {

/// How to read between the table's entries.
enum class TableInterpolation {
    Nearest,     ///< the nearest entry
    Bilinear,    ///< linear in θ and in φ (the default)
    CatmullRom,  ///< cubic Catmull-Rom in θ and φ, clamped to ≥ 0 (it can overshoot below zero)
};
std::string_view toString(TableInterpolation);

/// The angle system of the table's two axes: the photometric types of IES LM-63 (docs/photometry.md
/// has a drawing of each). In the light's frame a = axis, p = phi_zero, q = a × p:
enum class PhotometricSystem {
    TypeC,  ///< θ from a in [0, 180]; φ around a from p toward q, in [0, 360]. Indoor and street luminaires.
    TypeB,  ///< floodlights: V in [−90, 90] is the latitude toward the pole p, H in [−180, 180] turns the
            ///< plane about p, from a toward q. The beam centre H = V = 0 lies along a.
    TypeA,  ///< type B turned by 90° about a: the pole is q, H turns from a toward −p. Automotive lamps.
};
std::string_view toString(PhotometricSystem);

/// The table's first axis (`thetaDeg`) holds θ for type C and V for types A and B; the second
/// (`phiDeg`) holds φ for type C and H for types A and B. values[iPhi * thetaDeg.size() + iTheta] ≥ 0.
/// One φ entry means rotational symmetry. A φ (or H) range spanning exactly 360° is periodic.
/// Outside the table's angles the intensity is 0.
struct GoniometricTable {
    std::vector<double> thetaDeg;  ///< strictly ascending: θ within [0, 180], or V within [−90, 90]
    std::vector<double> phiDeg;    ///< strictly ascending: φ within [0, 360], or H within [−180, 180]
    std::vector<double> values;
    TableInterpolation interpolation = TableInterpolation::Bilinear;
    PhotometricSystem system = PhotometricSystem::TypeC;

    double at(std::size_t iPhi, std::size_t iTheta) const { return values[iPhi * thetaDeg.size() + iTheta]; }
    /// The interpolated intensity in the direction (θ, φ) of the light's frame (θ from the axis, φ from
    /// phi_zero toward axis × phi_zero), whatever the table's own system.
    double sample(double thetaDegrees, double phiDegrees) const;
    /// Whether the direction (θ, φ) lies inside the table's angles (outside, sample() is 0).
    bool contains(double thetaDegrees, double phiDegrees) const;
    /// The interpolated value at the table's own coordinates (θ, φ for type C; V, H for types A and B).
    double sampleTableCoordinates(double first, double second) const;
    bool containsTableCoordinates(double first, double second) const;
    /// The table's own coordinates of the direction (θ, φ) of the light's frame.
    void tableCoordinates(double thetaDegrees, double phiDegrees, double& first, double& second) const;
    /// Whether φ wraps around (one φ entry, or a φ range of exactly 360°).
    bool phiIsPeriodic() const;
    double maxValue() const;
};

}  // namespace lightlab
