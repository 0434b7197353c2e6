#pragma once
/// \file goniometric_table.hpp
/// A table I(θ, φ) of relative intensities (seed: "Goniometrische Lichtquelle: Abstrahlcharakteristik
/// wird per Tabelle beschrieben. Zur Ermittlung von I(λ) muß evtl. zwischen Tabelleneinträgen
/// interpoliert werden").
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

/// θ is the polar angle from the light's axis (0° = straight along the axis), φ the azimuth around it,
/// both in degrees. values[iPhi * thetaDeg.size() + iTheta] ≥ 0.
/// One φ entry means rotational symmetry. A φ range spanning exactly 360° is periodic.
/// Outside the θ range (or a non-periodic φ range) the intensity is 0.
struct GoniometricTable {
    std::vector<double> thetaDeg;  ///< strictly ascending, within [0, 180]
    std::vector<double> phiDeg;    ///< strictly ascending, within [0, 360]
    std::vector<double> values;
    TableInterpolation interpolation = TableInterpolation::Bilinear;

    double at(std::size_t iPhi, std::size_t iTheta) const { return values[iPhi * thetaDeg.size() + iTheta]; }
    /// The interpolated relative intensity in the direction (θ, φ).
    double sample(double thetaDegrees, double phiDegrees) const;
    /// Whether (θ, φ) lies inside the table's angles (outside, sample() is 0).
    bool contains(double thetaDegrees, double phiDegrees) const;
    /// Whether φ wraps around (one φ entry, or a φ range of exactly 360°).
    bool phiIsPeriodic() const;
    double maxValue() const;
};

}  // namespace lightlab
