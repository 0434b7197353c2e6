#pragma once
// The measurements of the photometry report (docs/photometry.md): each writes a CSV and a PNG into
// the output folder and prints a short summary.
#include <string>

namespace lightlab::report {

struct Options {
    bool quick = false;     ///< fewer trials and directions (seconds instead of a minute)
    std::string outDir;
};

/// Interpolation error of nearest / bilinear / Catmull-Rom against table resolution, on a smooth
/// analytic distribution sampled into tables of 30° … 0.5° steps.
void interpolationStudy(const Options&);
/// Error of each area-light estimator against the closed form, per sample count and per time.
void areaStudy(const Options&);
/// Polar diagrams (C0–C180 and C90–C270 sections) of four real IES files, through polarSection.
void polarStudy(const Options&);
/// The integrated flux of the real IES files by each interpolation, next to the declared lumens.
void iesFluxStudy(const Options&);

}  // namespace lightlab::report
