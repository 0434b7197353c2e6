// The benchmark's table, CSV and pictures (bench_report.hpp).
#include "bench_report.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "plots.hpp"

namespace lightlab::bench {

namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string giga(double perSecond) { return format("%.3f", perSecond / 1e9); }

std::string pad(std::string s, std::size_t width, bool right = false) {
    if (s.size() >= width) return s;
    return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::ofstream openForWriting(const std::string& file) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error(file + ": cannot be written");
    return out;
}

}  // namespace

void Report::computeSpeedups() {
    for (Row& r : rows) {
        const Row* naive = find(r.scene, "naive", "float");
        if (naive && r.timing.medianSeconds > 0)
            r.speedupVsNaive = naive->timing.medianSeconds / r.timing.medianSeconds;
    }
}

const Row* Report::find(const std::string& scene, const std::string& path, const std::string& variant) const {
    for (const Row& r : rows)
        if (r.scene == scene && r.path == path && r.variant == variant) return &r;
    return nullptr;
}

void Report::printTable(std::ostream& out) const {
    out << "\n";
    for (const SceneFacts& s : scenes) {
        out << s.name << " (" << s.width << "x" << s.height << ", " << s.coveredPixels << " covered pixels, "
            << s.lights << " lights; hit buffer traced in " << format("%.3f", s.hitBufferSeconds) << " s): " << s.why
            << "\n";
        out << "  " << pad("path", 10) << pad("variant", 17) << pad("simd", 8) << pad("thr", 4, true)
            << pad("G pl/s", 9, true) << pad("ns/pl", 9, true) << pad("max err", 10, true) << pad("rms err", 10, true)
            << pad("lvl", 5, true) << pad("edge", 6, true) << pad("culled", 8, true) << pad("x naive", 9, true) << "\n";
        for (const Row& r : rows) {
            if (r.scene != s.name) continue;
            out << "  " << pad(r.path, 10) << pad(r.variant, 17) << pad(r.simd, 8)
                << pad(std::to_string(r.threads), 4, true) << pad(giga(r.pixelLightsPerSecond()), 9, true)
                << pad(format("%.3f", r.nsPerPixelLight()), 9, true)
                << pad(format("%.2e", r.accuracy.maxAbsError), 10, true)
                << pad(format("%.2e", r.accuracy.rmsError), 10, true)
                << pad(std::to_string(r.accuracy.maxLevelDiff), 5, true)
                << pad(std::to_string(r.accuracy.edgePixels), 6, true)
                << pad(r.path == "fast" ? format("%.0f%%", 100 * r.culledFraction) : "", 8, true)
                << pad(r.speedupVsNaive ? format("%.1f", *r.speedupVsNaive) : "", 9, true) << "\n";
        }
        out << "\n";
    }
    if (!growth.empty()) {
        out << "How the cost grows (fast exact; naive where measured): milliseconds per frame\n";
        for (const char* kind : {"lights", "resolution"}) {
            for (const GrowthRow& g : growth) {
                if (g.kind != kind) continue;
                out << "  " << pad(kind, 11) << pad(g.path + " " + g.variant, 12)
                    << pad(std::to_string(g.threads) + " thr", 7) << pad(std::to_string(g.lights) + " lights", 11, true)
                    << pad(std::to_string(g.width) + "x" + std::to_string(g.height), 11, true)
                    << pad(format("%.3f ms", g.timing.medianSeconds * 1e3), 14, true)
                    << pad(format("%.3f G pl/s", g.pixelLights() / g.timing.medianSeconds / 1e9), 15, true);
                if (g.hitBufferSeconds > 0 && g.path == "fast" && g.threads > 1)
                    out << "   (hit buffer " << format("%.3f", g.hitBufferSeconds) << " s, SoA tiles "
                        << format("%.4f", g.prepareSeconds) << " s)";
                out << "\n";
            }
        }
        out << "\n";
    }

    out << "Summary (against the project's targets; pixel-light evaluations per second = covered pixels x lights / "
           "time):\n";
    auto figure = [&](const std::string& scene, const std::string& variant, const char* what, double target) {
        const Row* r = find(scene, "fast", variant);
        if (!r) return;
        out << "  " << pad(what, 44) << giga(r->pixelLightsPerSecond()) << " G pixel-light/s (" << r->simd << ", "
            << r->threads << " threads; target >= " << format("%.1f", target) << " G)";
        if (r->speedupVsNaive) out << ", " << format("%.0f", *r->speedupVsNaive) << "x the naive loop";
        out << "\n";
    };
    figure("S1", "exact", "S1, exact:", 3.0);
    figure("S1", "exact-avx2", "S1, exact, AVX2 only:", 1.5);
    figure("S1", "exact-noculling", "S1, exact, without tile culling:", 3.0);
    figure("S1-matte", "exact", "r_s = 0 (S1-matte), exact:", 5.0);
    figure("S1-directional", "exact", "directional + infinite viewer, exact:", 7.5);
    if (const Row* spectral = find("S1-spectral", "fast", "exact"), *rgb = find("S1", "fast", "exact"); spectral && rgb)
        out << "  " << pad("spectral S1 (S1-spectral), exact:", 44) << giga(spectral->pixelLightsPerSecond())
            << " G pixel-light/s = "
            << format("%.1f", 100 * spectral->pixelLightsPerSecond() / rgb->pixelLightsPerSecond())
            << "% of S1's, timed apart from it; "
            << "largest 8-bit difference from the explained path per wavelength: " << spectral->accuracy.maxLevelDiff
            << " (target <= 1)\n";
    if (spectralRate)
        out << "  " << pad("spectral S1 against S1, in pairs:", 44) << format("%.1f", 100 * spectralRate->median)
            << "% of S1's rate, median of " << spectralRate->rounds << " A-B-B-A rounds (quartiles "
            << format("%.1f", 100 * spectralRate->lowerQuartile) << "-"
            << format("%.1f", 100 * spectralRate->upperQuartile) << "%; "
            << format("%.2f", 1e3 * spectralRate->rgbSecondsPerFrame) << " ms against "
            << format("%.2f", 1e3 * spectralRate->spectralSecondsPerFrame) << " ms per frame, of that the set-up "
            << format("%.3f", 1e3 * spectralRate->rgbPlanSeconds) << " ms against "
            << format("%.3f", 1e3 * spectralRate->spectralPlanSeconds) << " ms; target >= 95%)\n";
    for (const std::string& line : bandWidthLines(bands)) out << "  " << line << "\n";
    if (const Row* naive = find("S1", "naive", "float"))
        out << "  " << pad("S1, naive loop (1 thread):", 44) << giga(naive->pixelLightsPerSecond())
            << " G pixel-light/s\n";
    if (const Row* r = find("S1", "fast", "exact"); r && r->speedupVsNaive)
        out << "  S1 exact is " << format("%.0f", *r->speedupVsNaive)
            << "x the naive baseline of this run (target >= 80x)\n";
    if (peakFlopsPerSecond > 0) {
        const double bound = peakFlopsPerSecond / kS1FlopPerPixelLight;
        out << "  arithmetic bound: " << format("%.1f", peakFlopsPerSecond / 1e9) << " GFLOP/s measured peak FMA ("
            << peakTarget << ", " << peakThreads << " threads) / " << kS1FlopPerPixelLight
            << " FLOP per pixel-light = " << giga(bound) << " G pixel-light/s\n";
        if (peakThreads > 1 && peakFlopsOneThread > 0)
            out << "    (one thread alone: " << format("%.1f", peakFlopsOneThread / 1e9) << " GFLOP/s; the "
                << peakThreads << " threads together reach " << format("%.2f", peakFlopsPerSecond / peakFlopsOneThread)
                << "x that"
                << (peakFlopsPerSecond < 1.5 * peakFlopsOneThread ? ": they share FMA units (hyperthreads of one core?)"
                                                                  : "")
                << ")\n";
        for (const char* variant : {"exact", "exact-noculling"}) {
            if (const Row* r = find("S1", "fast", variant))
                out << "    S1 fast " << variant << " reaches "
                    << format("%.0f", 100 * r->pixelLightsPerSecond() / bound) << "% of it"
                    << (r->culledFraction > 0
                            ? format(" (tile culling skipped %.0f%% of the tile-light pairs)", 100 * r->culledFraction)
                            : "")
                    << "\n";
        }
    }
    if (sqrtLanesPerSecond > 0 && divLanesPerSecond > 0) {
        // Seconds of divider work per pixel of S1, over its 7 lights.
        const double perPixel = kS1SqrtPerPixel / sqrtLanesPerSecond + kS1DivisionsPerPixel / divLanesPerSecond;
        const double bound = 7 / perPixel;
        out << "  divider bound: " << giga(sqrtLanesPerSecond) << " G square roots/s and " << giga(divLanesPerSecond)
            << " G divisions/s measured (lanes, " << peakTarget << ", " << peakThreads
            << " threads); the exact kernel's " << kS1SqrtPerPixel << " square roots and " << kS1DivisionsPerPixel
            << " divisions per pixel of S1 allow " << giga(bound) << " G pixel-light/s\n";
        if (const Row* r = find("S1", "fast", "exact"))
            out << "    S1 fast exact reaches " << format("%.0f", 100 * r->pixelLightsPerSecond() / bound)
                << "% of it\n";
    }
    if (!planLines.empty()) {
        out << "\nThe shading plan for S1 (made once per frame):\n";
        for (const std::string& line : planLines) out << "  " << line << "\n";
    }
    for (const std::string& n : notes) out << "note: " << n << "\n";
    out << "conditions: " << conditions << "\n";
}

void Report::writeCsv(const std::string& file) const {
    std::ofstream out = openForWriting(file);
    // The first ten columns are the contract (docs/design.md#bench-csv); the rest say how each figure came about.
    out << "scene,path,variant,threads,pixel_lights_per_s,ns_per_pixel_light,max_abs_err,rms_err,max_level_diff,"
           "speedup_vs_naive,simd,width,height,covered_pixels,lights,seconds_per_frame,seconds_per_frame_min,samples,"
           "edge_pixels,edge_max_level_diff,culled_fraction,prepare_seconds,hit_buffer_seconds\n";
    for (const Row& r : rows) {
        double hit = 0;
        for (const SceneFacts& s : scenes)
            if (s.name == r.scene) hit = s.hitBufferSeconds;
        out << r.scene << ',' << r.path << ',' << r.variant << ',' << r.threads << ','
            << format("%.6g", r.pixelLightsPerSecond()) << ',' << format("%.6g", r.nsPerPixelLight()) << ','
            << format("%.6g", r.accuracy.maxAbsError) << ',' << format("%.6g", r.accuracy.rmsError) << ','
            << r.accuracy.maxLevelDiff << ',' << (r.speedupVsNaive ? format("%.6g", *r.speedupVsNaive) : "") << ','
            << r.simd << ',' << r.width << ',' << r.height << ',' << r.coveredPixels << ',' << r.lights << ','
            << format("%.6g", r.timing.medianSeconds) << ',' << format("%.6g", r.timing.minSeconds) << ','
            << r.timing.samples << ',' << r.accuracy.edgePixels << ',' << r.accuracy.edgeMaxLevelDiff << ','
            << format("%.4f", r.culledFraction) << ',' << format("%.6g", r.prepareSeconds) << ',' << format("%.6g", hit)
            << '\n';
    }
}

void Report::writeGrowthCsv(const std::string& file) const {
    std::ofstream out = openForWriting(file);
    out << "kind,path,variant,threads,lights,width,height,covered_pixels,seconds_per_frame,pixel_lights_per_s,"
           "ns_per_pixel_light,hit_buffer_seconds,prepare_seconds\n";
    for (const GrowthRow& g : growth) {
        const double t = g.timing.medianSeconds;
        out << g.kind << ',' << g.path << ',' << g.variant << ',' << g.threads << ',' << g.lights << ',' << g.width
            << ',' << g.height << ',' << g.coveredPixels << ',' << format("%.6g", t) << ','
            << format("%.6g", g.pixelLights() / t) << ',' << format("%.6g", t * 1e9 / g.pixelLights()) << ','
            << format("%.6g", g.hitBufferSeconds) << ',' << format("%.6g", g.prepareSeconds) << '\n';
    }
}

void Report::writePlots(const std::string& paretoFile, const std::string& growthFile) const {
    std::vector<ParetoPoint> points;
    for (const Row& r : rows)
        if (r.scene == "S1")
            points.push_back({r.path + " " + r.variant, r.path, r.nsPerPixelLight(), r.accuracy.maxAbsError});
    writeParetoPlot(paretoFile, "LightLab benchmark S1: error against time (" + conditions.substr(0, 10) + ")", points);
    if (growth.empty()) return;
    std::vector<GrowthSeries> byLights, byPixels;
    for (const char* kind : {"lights", "resolution"}) {
        for (const std::string path : {"fast", "naive"}) {
            for (bool oneThread : {false, true}) {
                GrowthSeries s;
                for (const GrowthRow& g : growth) {
                    if (g.kind != kind || g.path != path || (g.threads == 1) != oneThread) continue;
                    s.label = path + " " + g.variant + ", " + std::to_string(g.threads) +
                              (g.threads == 1 ? " thread" : " threads");
                    s.path = path;
                    s.x.push_back(std::string(kind) == "lights" ? double(g.lights) : double(g.width) * g.height);
                    s.seconds.push_back(g.timing.medianSeconds);
                }
                if (!s.x.empty()) (std::string(kind) == "lights" ? byLights : byPixels).push_back(s);
            }
        }
    }
    writeGrowthPlot(growthFile,
                    "How the cost grows: time per frame (S1's scene, fast path exact; naive for comparison)", byLights,
                    byPixels);
}

}  // namespace lightlab::bench
