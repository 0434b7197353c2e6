#pragma once
// The benchmark's photometry section (docs/photometry.md#in-the-benchmark): the area-light estimators against the closed form
// (error per sample count and per time, log-log, with the expected slopes marked) and the goniometric
// table's three interpolations against table resolution. The measurements are the photometry
// report's studies (bench/photometry/studies.hpp); this section puts their CSV and PNG next to
// the benchmark's own outputs and prints a short table with the measured slopes.
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace lightlab::bench {

struct PhotometrySectionOptions {
    bool quick = false, smoke = false;
    std::string csv;   ///< the benchmark's --csv FILE: photometry CSVs are FILE-photometry-*.csv beside it
    std::string plot;  ///< the benchmark's --plot FILE.png: pictures are FILE-photometry-*.png beside it
};

/// What the section measured (the studies' rows) and the files it wrote.
struct PhotometrySection;

/// Runs both studies, writes
///   STEM-photometry-area-convergence.csv   configuration,estimator,samples,trials,rms_relative_error,ns_per_estimate,exact
///   STEM-photometry-interpolation.csv      interpolation,step_deg,table_entries,rms_error,max_error,relative_rms_error,ns_per_sample
///   PLOTSTEM-photometry-area-convergence.png, -area-time.png, -interpolation.png
/// and keeps the rows for printPhotometrySection.
std::shared_ptr<const PhotometrySection> measurePhotometrySection(const PhotometrySectionOptions&);
/// The short table (error at N = 16 and the largest N, measured slopes; interpolation orders) and the files.
void printPhotometrySection(const PhotometrySection&, std::ostream& out);

}  // namespace lightlab::bench
