#pragma once
// The measurements of the photometry report (docs/photometry.md): each writes a CSV and a PNG and
// returns its rows, so that `lightlab bench` can print a short table of them (bench/src/photometry_section.cpp).
#include <cstddef>
#include <string>
#include <vector>

namespace lightlab::report {

struct Options {
    bool quick = false;  ///< fewer trials and directions (seconds instead of ten)
    bool smoke = false;  ///< a handful of trials: checks that everything runs (figures meaningless)
    std::string outDir;  ///< the report's folder (files photometry-NAME)
    /// When set, the path prefixes of the CSV and PNG files instead of outDir + "/photometry-"
    /// (the benchmark: FILE-photometry-NAME next to its own --csv FILE and --plot FILE.png).
    std::string csvPrefix, pngPrefix;
    bool verbose = true;  ///< print every row (the report); the benchmark prints its own short table
    std::string csv(const std::string& name) const {
        return (csvPrefix.empty() ? outDir + "/photometry-" : csvPrefix) + name;
    }
    std::string png(const std::string& name) const {
        return (pngPrefix.empty() ? outDir + "/photometry-" : pngPrefix) + name;
    }
};

/// One line of photometry-interpolation.csv.
struct InterpolationRow {
    std::string interpolation;  ///< nearest | bilinear | catmull-rom
    double stepDeg = 0;         ///< the table's step in θ and φ
    std::size_t tableEntries = 0;
    double rmsError = 0, maxError = 0;
    double relativeRmsError = 0;  ///< rmsError / mean I
    double nsPerSample = 0;
};
struct InterpolationStudy {
    std::vector<InterpolationRow> rows;
    std::vector<std::string> files;  ///< what was written
};

/// One line of photometry-area-convergence.csv (estimator closed-form: samples 0, error 0).
struct AreaRow {
    std::string configuration, estimator;
    int samples = 0, trials = 0;
    double rmsRelativeError = 0;
    double nsPerEstimate = 0;
    double exact = 0;  ///< the closed form's value (projected solid angle)
};
struct AreaStudy {
    std::vector<AreaRow> rows;
    std::vector<std::string> files;
};

/// Interpolation error of nearest / bilinear / Catmull-Rom against table resolution, on a smooth
/// analytic distribution sampled into tables of 30° … 0.5° steps.
InterpolationStudy interpolationStudy(const Options&);
/// Error of each area-light estimator against the closed form, per sample count and per time.
AreaStudy areaStudy(const Options&);
/// Polar diagrams (C0–C180 and C90–C270 sections) of four real IES files, through polarSection.
void polarStudy(const Options&);
/// The integrated flux of the real IES files by each interpolation, next to the declared lumens.
void iesFluxStudy(const Options&);

/// The slope of log y against log x by least squares over the points with x in [xMin, xMax]
/// (y ≤ 0 skipped); 0 if fewer than two points. The measured order of convergence.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y, double xMin, double xMax);

}  // namespace lightlab::report
