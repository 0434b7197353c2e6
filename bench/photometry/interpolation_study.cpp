// Interpolation error against table resolution (docs/photometry.md#interpolation: "each measured against a smooth analytic
// distribution sampled into a table — error against table resolution").
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>

#include "lightlab/lights/goniometric_table.hpp"
#include "plot.hpp"
#include "studies.hpp"

namespace lightlab::report {

namespace {

constexpr double kRadians = std::numbers::pi / 180;

/// Smooth on the sphere (through the poles too) and > 0: a lobe toward w, a cos² term and a tilt.
double analytic(double thetaDeg, double phiDeg) {
    const double t = thetaDeg * kRadians, p = phiDeg * kRadians;
    const double x = std::sin(t) * std::cos(p), y = std::sin(t) * std::sin(p), z = std::cos(t);
    const double wx = 0.5, wy = 0.2, wz = 0.8, wn = std::sqrt(wx * wx + wy * wy + wz * wz);
    return std::exp(2 * ((x * wx + y * wy + z * wz) / wn - 1)) + 0.3 * z * z + 0.1 * x + 0.15;
}

GoniometricTable tabulate(double step, TableInterpolation interpolation) {
    GoniometricTable t;
    t.interpolation = interpolation;
    const int nTheta = int(std::lround(180 / step)), nPhi = int(std::lround(360 / step));
    for (int i = 0; i <= nTheta; ++i) t.thetaDeg.push_back(180.0 * i / nTheta);
    for (int j = 0; j <= nPhi; ++j) t.phiDeg.push_back(360.0 * j / nPhi);
    for (double p : t.phiDeg)
        for (double th : t.thetaDeg) t.values.push_back(analytic(th, p));
    return t;
}

}  // namespace

InterpolationStudy interpolationStudy(const Options& options) {
    InterpolationStudy result;
    const std::vector<double> stepsDeg = {30, 20, 15, 10, 7.5, 5, 3, 2.5, 2, 1.5, 1, 0.5};
    const int directions = options.smoke ? 200 : options.quick ? 4000 : 40000;
    // The same random directions (uniform on the sphere) for every table.
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<std::pair<double, double>> dirs;
    double meanValue = 0;
    for (int i = 0; i < directions; ++i) {
        dirs.push_back({std::acos(2 * u(rng) - 1) / kRadians, 360 * u(rng)});
        meanValue += analytic(dirs.back().first, dirs.back().second) / directions;
    }
    const std::string csvPath = options.csv("interpolation.csv");
    std::ofstream csv(csvPath);
    csv.precision(10);
    csv << "interpolation,step_deg,table_entries,rms_error,max_error,relative_rms_error,ns_per_sample\n";
    const TableInterpolation methods[] = {TableInterpolation::Nearest, TableInterpolation::Bilinear,
                                          TableInterpolation::CatmullRom};
    const Rgb colours[] = {{200, 80, 40}, {40, 110, 200}, {30, 150, 70}};
    Chart rmsChart{
        "Interpolation error vs table step (smooth analytic I)", "table step (degrees)", "relative RMS error", {}, {}};
    Chart maxChart{"Largest error vs table step", "table step (degrees)", "max error / mean I", {}, {}};
    if (options.verbose)
        std::printf("interpolation: relative RMS error (mean I = %.4f) over %d directions\n", meanValue, directions);
    for (int m = 0; m < 3; ++m) {
        Series rms{std::string(toString(methods[m])), {}, {}, colours[m]}, mx = rms;
        for (double step : stepsDeg) {
            const GoniometricTable t = tabulate(step, methods[m]);
            double sum2 = 0, worst = 0;
            const auto start = std::chrono::steady_clock::now();
            for (const auto& [theta, phi] : dirs) {
                const double e = t.sample(theta, phi) - analytic(theta, phi);
                sum2 += e * e;
                worst = std::max(worst, std::abs(e));
            }
            const double ns =
                std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / directions;
            const double rmsError = std::sqrt(sum2 / directions);
            csv << toString(methods[m]) << "," << step << "," << t.values.size() << "," << rmsError << "," << worst
                << "," << rmsError / meanValue << "," << ns << "\n";
            result.rows.push_back(
                {std::string(toString(methods[m])), step, t.values.size(), rmsError, worst, rmsError / meanValue, ns});
            rms.x.push_back(step);
            rms.y.push_back(rmsError / meanValue);
            mx.x.push_back(step);
            mx.y.push_back(worst / meanValue);
            if (options.verbose)
                std::printf("  %-12s step %5.2f°: %.3e (max %.3e)\n", std::string(toString(methods[m])).c_str(), step,
                            rmsError / meanValue, worst / meanValue);
        }
        rmsChart.series.push_back(rms);
        maxChart.series.push_back(mx);
    }
    // Reference slopes through each method's 10° point (a little above it): h¹, h², h³.
    for (Chart* c : {&rmsChart, &maxChart}) {
        c->legendAtBottom = true;
        const char* labels[] = {"slope 1 (h)", "slope 2 (h^2)", "slope 3 (h^3)"};
        for (int m = 0; m < 3; ++m) {
            const auto& s = c->series[std::size_t(m)];
            const double y10 = s.y[3];  // step 10°
            const Rgb light{(unsigned char)((colours[m].r + 255) / 2), (unsigned char)((colours[m].g + 255) / 2),
                            (unsigned char)((colours[m].b + 255) / 2)};
            c->series.push_back(slopeLine(labels[m], m + 1, 10, y10 * 1.6, 0.5, 30, light));
        }
    }
    writeChartsPng({rmsChart, maxChart}, 2, options.png("interpolation.png"));
    result.files = {csvPath, options.png("interpolation.png")};
    if (options.verbose) std::printf("  wrote %s and %s\n", csvPath.c_str(), result.files[1].c_str());
    return result;
}

}  // namespace lightlab::report
