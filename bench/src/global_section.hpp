#pragma once
// The benchmark's section on the estimator beyond the local model (docs/global.md#bench,
// docs/performance.md#global): RMS error against paths per pixel and against run time, on all cores,
// for the white furnace (against its closed form, E40) and a lit ball on a floor (against a run with
// 8 times the largest number of paths), with the fitted slope of log error against log paths
// (expected -1/2, E39).
#include <memory>
#include <ostream>
#include <string>

namespace lightlab::bench {

struct GlobalSectionOptions {
    bool quick = false, smoke = false;
    unsigned threads = 0;  ///< 0: every core
    std::string csv;       ///< the benchmark's --csv FILE: this section writes FILE-global-convergence.csv
    std::string plot;      ///< the benchmark's --plot FILE.png: FILE-global-convergence.png
};

struct GlobalSection;

/// Measures both scenes for 1, 2, 4, … paths per pixel and writes
///   STEM-global-convergence.csv   scene,reference,samples_per_pixel,pixels,threads,seconds,ns_per_path,rms_error
///   PLOTSTEM-global-convergence.png (error against paths, error against seconds; log-log)
std::shared_ptr<const GlobalSection> measureGlobalSection(const GlobalSectionOptions&);
/// The short table (error at 1 path and at the most, seconds, slope) and the files written.
void printGlobalSection(const GlobalSection&, std::ostream& out);

}  // namespace lightlab::bench
