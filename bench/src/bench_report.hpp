#pragma once
// What `lightlab bench` measured, and how it is shown: terminal table, CSV, pictures.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "measure.hpp"
#include "spectral_bands.hpp"
#include "spectral_rate.hpp"

namespace lightlab::bench {

/// One row of the main table (CSV: docs/design.md#bench-csv, the contract columns, then extra columns).
struct Row {
    std::string scene, path, variant, simd;
    unsigned threads = 1;
    int width = 0, height = 0;
    std::size_t coveredPixels = 0, lights = 0;
    Timing timing;
    Accuracy accuracy;
    std::optional<double> speedupVsNaive;
    double culledFraction = 0;  ///< fast path: share of (tile, light) pairs skipped by tile culling
    double prepareSeconds = 0;  ///< fast path: hit buffer → SoA tiles (once per camera)
    double pixelLights() const { return double(coveredPixels) * double(lights); }
    double pixelLightsPerSecond() const { return timing.medianSeconds > 0 ? pixelLights() / timing.medianSeconds : 0; }
    double nsPerPixelLight() const { return pixelLights() > 0 ? timing.medianSeconds * 1e9 / pixelLights() : 0; }
};

struct SceneFacts {
    std::string name, why;
    int width = 0, height = 0;
    std::size_t coveredPixels = 0, lights = 0;
    double hitBufferSeconds = 0;  ///< tracing the camera rays, timed apart from shading
};

/// One point of the growth curves.
struct GrowthRow {
    std::string kind;  ///< "lights" or "resolution"
    std::string path, variant;
    unsigned threads = 1;
    int lights = 0, width = 0, height = 0;
    std::size_t coveredPixels = 0;
    Timing timing;
    double hitBufferSeconds = 0, prepareSeconds = 0;
    double pixelLights() const { return double(coveredPixels) * double(lights); }
};

struct Report {
    std::string conditions;
    std::vector<SceneFacts> scenes;
    std::vector<Row> rows;
    std::vector<GrowthRow> growth;
    std::vector<std::string> notes, planLines;
    std::vector<BandRow> bands;              ///< S1-spectral: each band width and the RGB model against 1 nm
    std::optional<PairedRate> spectralRate;  ///< S1-spectral against S1, timed in alternating pairs
    double peakFlopsPerSecond = 0, peakFlopsOneThread = 0;
    unsigned peakThreads = 1;
    std::string peakTarget;
    double sqrtLanesPerSecond = 0, divLanesPerSecond = 0;  ///< the divider's measured rates, all threads

    /// speedup_vs_naive of every row of a scene that has a naive row: naive time / row time.
    void computeSpeedups();
    const Row* find(const std::string& scene, const std::string& path, const std::string& variant) const;

    void printTable(std::ostream&) const;
    void writeCsv(const std::string& file) const;
    void writeGrowthCsv(const std::string& file) const;
    /// Error against time for S1 (log-log, Pareto front), and the growth curves.
    void writePlots(const std::string& paretoFile, const std::string& growthFile) const;
};

/// FLOP per pixel-light of S1's shading, counted for the arithmetic bound (bench/README.md).
inline constexpr double kS1FlopPerPixelLight = 68.6;
/// Exact square roots and divisions per covered pixel of S1 in the fast exact kernel: e (1 + 1), the
/// directional light with a local viewer (0 + 1), each of the 4 point and 2 spot lights (1 + 1).
inline constexpr double kS1SqrtPerPixel = 7, kS1DivisionsPerPixel = 8;

}  // namespace lightlab::bench
