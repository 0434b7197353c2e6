// Area-light estimators against the closed form (docs/photometry.md#in-the-benchmark: "the benchmark plots error against sample
// count for each estimator, with the expected N^-1/2 and better slopes marked, and against time").
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "lightlab/photometry/area_irradiance.hpp"
#include "lightlab/photometry/area_sampling.hpp"
#include "plot.hpp"
#include "studies.hpp"

namespace lightlab::report {

namespace {

constexpr double kPi = std::numbers::pi;

struct Configuration {
    std::string name, title;
    AreaLight light;
    Vec3 x, n;
};

std::vector<Configuration> configurations() {
    std::vector<Configuration> c;
    AreaLight rect;  // a large panel close above an oblique receiver
    rect.center = {0, 0, 1};
    rect.edgeU = {0, 1.5, 0};
    rect.edgeV = {2, 0, 0};
    c.push_back({"rectangle",
                 "Rectangle 2 x 1.5 at distance 1, oblique receiver",
                 rect,
                 {0.4, 0.3, 0},
                 glm::normalize(Vec3(0.3, 0.1, 1))});
    AreaLight d;  // a disk cut by the receiver's horizon: the integrand has a kink
    d.shape = AreaShape::Disk;
    d.center = {0, 0, 1};
    d.diskNormal = glm::normalize(Vec3(0.2, 0, -1));
    d.radius = 0.8;
    c.push_back({"disk-horizon",
                 "Disk r = 0.8 cut by the receiver's horizon",
                 d,
                 {0.5, 0, 0.2},
                 glm::normalize(Vec3(1, 0.2, 0.6))});
    AreaLight p;  // a small distant pentagon: all estimators easy, solid angle nearly exact
    p.shape = AreaShape::Polygon;
    p.center = {0, 0, 4};
    for (int k = 0; k < 5; ++k) {
        const double t = -2 * kPi * k / 5;  // clockwise seen from +z: the front faces down
        p.polygonOffsets.push_back({0.5 * std::cos(t), 0.4 * std::sin(t), 0});
    }
    c.push_back(
        {"pentagon-far", "Pentagon (area 0.48) at distance 4", p, {0.3, 0, 0}, glm::normalize(Vec3(0, 0.2, 1))});
    return c;
}

}  // namespace

AreaStudy areaStudy(const Options& options) {
    AreaStudy result;
    const std::vector<int> counts = options.smoke   ? std::vector<int>{1, 4, 16, 64}
                                    : options.quick ? std::vector<int>{1, 4, 16, 64, 256, 1024}
                                                    : std::vector<int>{1, 4, 16, 64, 256, 1024, 4096, 16384};
    const AreaEstimator estimators[] = {AreaEstimator::UniformArea, AreaEstimator::Stratified,
                                        AreaEstimator::SolidAngle};
    const Rgb colours[] = {{200, 80, 40}, {40, 110, 200}, {30, 150, 70}};
    const std::string csvPath = options.csv("area-convergence.csv");
    std::ofstream csv(csvPath);
    csv.precision(10);
    csv << "configuration,estimator,samples,trials,rms_relative_error,ns_per_estimate,exact\n";
    std::vector<Chart> errorCharts, timeCharts;
    for (const Configuration& c : configurations()) {
        const double exact = projectedSolidAngle(c.light, c.x, c.n);
        // The closed form's own cost, for the time chart's note.
        const int repeats = options.smoke ? 20 : options.quick ? 2000 : 200000;
        double sink = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repeats; ++i) sink += projectedSolidAngle(c.light, c.x + Vec3(0, 0, 1e-12 * i), c.n);
        const double closedNs =
            std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / repeats;
        csv << c.name << ",closed-form,0,0,0," << closedNs << "," << exact << "\n";
        result.rows.push_back({c.name, "closed-form", 0, 0, 0, closedNs, exact});
        if (options.verbose)
            std::printf("area %s: closed form %.10f (%.0f ns; checksum %.3g)\n", c.name.c_str(), exact, closedNs,
                        sink / repeats);

        Chart errorChart{c.title, "samples N", "relative RMS error", {}, {}};
        Chart timeChart{c.title, "time per estimate (ns)", "relative RMS error", {}, {}};
        char note[96];
        std::snprintf(note, sizeof note, "closed form: exact, %.0f ns", closedNs);
        timeChart.notes.push_back(note);
        for (int e = 0; e < 3; ++e) {
            Series byCount{std::string(toString(estimators[e])), {}, {}, colours[e]}, byTime = byCount;
            for (int n : counts) {
                // Quick: enough trials that the measured slopes are within a few hundredths of the full run's.
                const int trials = options.smoke ? 8 : options.quick ? (n <= 64 ? 400 : 100) : (n <= 1024 ? 2000 : 400);
                double sum2 = 0;
                const auto start = std::chrono::steady_clock::now();
                for (int t = 0; t < trials; ++t) {
                    const auto samples = sampleAreaLight(c.light, c.x, estimators[e], n, 7919 * std::uint64_t(t) + 1);
                    const double v = estimateProjectedSolidAngle(samples, c.n);
                    sum2 += (v - exact) * (v - exact);
                }
                const double ns =
                    std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / trials;
                const double error = std::sqrt(sum2 / trials) / exact;
                // Stratified rounds N up to k × k: plot it at the count it really used.
                const int used = estimators[e] == AreaEstimator::Stratified
                                     ? int(std::pow(std::ceil(std::sqrt(double(n)) - 1e-9), 2))
                                     : n;
                csv << c.name << "," << toString(estimators[e]) << "," << used << "," << trials << "," << error << ","
                    << ns << "," << exact << "\n";
                result.rows.push_back({c.name, std::string(toString(estimators[e])), used, trials, error, ns, exact});
                byCount.x.push_back(used);
                byCount.y.push_back(error);
                byTime.x.push_back(ns);
                byTime.y.push_back(error);
                if (options.verbose)
                    std::printf("  %-11s N = %5d: %.3e  (%.0f ns)\n", std::string(toString(estimators[e])).c_str(),
                                used, error, ns);
            }
            errorChart.series.push_back(byCount);
            timeChart.series.push_back(byTime);
        }
        // Expected slopes through the uniform estimator's N = 16 point.
        const Rgb grey{120, 120, 120};
        const double y16 = errorChart.series[0].y[2];
        const double nMax = counts.back();
        errorChart.series.push_back(slopeLine("N^-1/2", -0.5, 16, y16 * 1.5, 1, nMax, grey));
        errorChart.series.push_back(slopeLine("N^-3/4", -0.75, 16, y16 * 0.5, 1, nMax, Rgb{160, 120, 60}));
        errorChart.series.push_back(slopeLine("N^-1", -1.0, 16, y16 * 0.15, 1, nMax, Rgb{90, 90, 170}));
        errorCharts.push_back(errorChart);
        timeCharts.push_back(timeChart);
    }
    writeChartsPng(errorCharts, 3, options.png("area-convergence.png"));
    writeChartsPng(timeCharts, 3, options.png("area-time.png"));
    result.files = {csvPath, options.png("area-convergence.png"), options.png("area-time.png")};
    if (options.verbose)
        std::printf("  wrote %s, %s, %s\n", csvPath.c_str(), result.files[1].c_str(), result.files[2].c_str());
    return result;
}

}  // namespace lightlab::report
