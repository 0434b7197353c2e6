#include "global_section.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "lightlab/global/progressive_render.hpp"
#include "lightlab/parallel.hpp"
#include "plot.hpp"
#include "studies.hpp"

namespace lightlab::bench {

namespace {

/// FILE.ext → FILE-global-convergence.ext2 beside it.
std::string besideWith(const std::string& file, const std::string& ext) {
    const std::filesystem::path p(file);
    return (p.parent_path() / (p.stem().string() + "-global-convergence" + ext)).string();
}

/// A closed 4 × 4 × 4 room of albedo 0.6 whose walls emit 1 (E40): exactly 1 / (1 − 0.6) = 2.5 everywhere.
Scene furnace() {
    Scene s;
    s.width = s.height = 32;
    s.camera.position = {0.3, -0.2, 0.5};
    s.camera.target = {1, 0.4, -1};
    s.camera.fovDeg = 90;
    Material wall;
    wall.diffuse = Color::gray(0.6);
    wall.specular = {0, 0, 0};
    s.objects.push_back({"room", Box{{0, 0, 0}, {4, 4, 4}}, wall});
    global::GlobalSettings g;
    g.bounces = global::kUnlimitedBounces;
    g.rouletteAfter = 0;
    g.ambient = false;
    g.surfaceEmission = Color::gray(1);
    s.global = g;
    return s;
}

/// A red ball on a white floor beside a white wall, a point light and a square area light: shadows,
/// penumbrae and colour bleeding, all bounces.
Scene ballOnFloor() {
    Scene s;
    s.width = s.height = 32;
    s.camera.position = {0, 2.2, 6};
    s.camera.target = {0, 0.6, 0};
    Material white, red;
    white.diffuse = Color::gray(0.75);
    white.specular = {0, 0, 0};
    red.diffuse = {0.8, 0.15, 0.1};
    red.specular = Color::gray(0.3);
    s.objects.push_back({"floor", Plane{{0, 0, 0}, {0, 1, 0}, 0}, white});
    s.objects.push_back({"wall", Plane{{0, 0, -1.5}, {0, 0, 1}, 0}, white});
    s.objects.push_back({"ball", Sphere{{0, 0.7, 0}, 0.7}, red});
    PointLight bulb;
    bulb.position = {2, 3, 2};
    bulb.intensity = Color::gray(0.8);
    s.lights.push_back({"bulb", bulb, true, {}});
    AreaLight panel;
    panel.center = {-1.5, 3, 1};
    panel.edgeU = {1, 0, 0};
    panel.edgeV = {0, 0, -1};  // facing down
    panel.radiance = Color::gray(0.3);
    s.lights.push_back({"panel", panel, true, {}});
    global::GlobalSettings g;
    g.bounces = global::kUnlimitedBounces;
    g.ambient = false;
    g.areaShadowSamples = 4;
    s.global = g;
    return s;
}

struct Run {
    int samples = 0;
    double seconds = 0, rmsError = 0;
};

/// One pass of `samples` paths per pixel. `seconds` is the fastest of repeated runs (at least one,
/// more while they take under 0.2 s together): a run of milliseconds is dominated by whatever else
/// the machine does, and the fastest is the least disturbed. Each repetition draws the same paths.
std::vector<Color> render(const Scene& scene, int samples, std::uint64_t seed, unsigned threads, double& seconds) {
    global::GlobalSettings g = *scene.global;
    g.samples = samples;
    g.seed = seed;
    global::ProgressiveRender r(scene, g);
    r.setThreadCount(threads);
    double total = 0;
    seconds = 1e300;
    do {
        r.reset();
        const auto start = std::chrono::steady_clock::now();
        r.addPasses(1);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        seconds = std::min(seconds, s);
        total += s;
    } while (total < 0.2);
    std::vector<Color> image = r.mean();
    for (std::size_t i = 0; i < image.size(); ++i)
        if (!r.hits().pixels[i].hit()) image[i] = Color{-1, -1, -1};  // marks background for rmsAgainst
    return image;
}

double rmsAgainst(const std::vector<Color>& image, const std::vector<Color>& reference) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < image.size(); ++i) {
        if (image[i].r < 0) continue;
        for (int c = 0; c < 3; ++c) sum += (image[i][c] - reference[i][c]) * (image[i][c] - reference[i][c]);
        n += 3;
    }
    return n ? std::sqrt(sum / n) : 0;
}

}  // namespace

struct GlobalCurve {
    std::string scene, reference;
    int pixels = 0;
    std::vector<Run> runs;
    double slope = 0;
};
struct GlobalSection {
    std::vector<GlobalCurve> curves;
    unsigned threads = 1;
    std::vector<std::string> files;
};

std::shared_ptr<const GlobalSection> measureGlobalSection(const GlobalSectionOptions& o) {
    auto section = std::make_shared<GlobalSection>();
    section->threads = o.threads ? o.threads : workerThreadCount();
    // The reference of the lit scene has 8 times the paths of the largest run: its own noise adds
    // 1/8 of that run's variance, which flattens the fitted slope by about 0.01.
    const int maxSamples = o.smoke ? 4 : (o.quick ? 32 : 128);
    for (int which = 0; which < 2; ++which) {
        const Scene scene = which == 0 ? furnace() : ballOnFloor();
        GlobalCurve curve;
        curve.scene = which == 0 ? "furnace" : "ball-on-floor";
        std::vector<Color> reference;
        double unused = 0;
        if (which == 0) {
            curve.reference = "closed form 2.5 (E40)";
            reference.assign(std::size_t(scene.width * scene.height), Color::gray(2.5));
        } else {
            const int refSamples = 8 * maxSamples;
            curve.reference = std::to_string(refSamples) + " paths per pixel";
            reference = render(scene, refSamples, 1000003, section->threads, unused);  // a seed no run below uses
        }
        for (int n = 1; n <= maxSamples; n *= 2) {
            Run run;
            run.samples = n;
            const std::vector<Color> image = render(scene, n, std::uint64_t(n), section->threads, run.seconds);
            run.rmsError = rmsAgainst(image, reference);
            curve.pixels = 0;
            for (const Color& c : image) curve.pixels += c.r >= 0;
            curve.runs.push_back(run);
        }
        std::vector<double> x, y;
        for (const Run& r : curve.runs) x.push_back(r.samples), y.push_back(r.rmsError);
        curve.slope = report::logLogSlope(x, y, 1, 1e9);
        section->curves.push_back(curve);
    }

    const std::string csv = besideWith(o.csv, ".csv"), png = besideWith(o.plot, ".png");
    for (const std::string& f : {csv, png}) {
        const std::filesystem::path dir = std::filesystem::path(f).parent_path();
        if (!dir.empty()) std::filesystem::create_directories(dir);
    }
    std::ofstream out(csv);
    out << "scene,reference,samples_per_pixel,pixels,threads,seconds,ns_per_path,rms_error\n";
    for (const GlobalCurve& c : section->curves)
        for (const Run& r : c.runs)
            out << c.scene << "," << c.reference << "," << r.samples << "," << c.pixels << "," << section->threads
                << "," << r.seconds << "," << r.seconds * 1e9 / (double(r.samples) * c.pixels) << "," << r.rmsError
                << "\n";
    section->files.push_back(csv);

    const report::Rgb colours[2] = {{31, 119, 180}, {214, 39, 40}};
    report::Chart bySamples{
        "Global estimator: RMS error against paths per pixel", "paths per pixel", "RMS error", {}, {}, false};
    report::Chart byTime{
        "Global estimator: RMS error against run time", "seconds (all cores)", "RMS error", {}, {}, true};
    for (std::size_t i = 0; i < section->curves.size(); ++i) {
        const GlobalCurve& c = section->curves[i];
        report::Series s, t;
        char label[120];
        std::snprintf(label, sizeof label, "%s (slope %+.2f)", c.scene.c_str(), c.slope);
        s.label = t.label = label;
        s.color = t.color = colours[i];
        for (const Run& r : c.runs) {
            s.x.push_back(r.samples), s.y.push_back(r.rmsError);
            t.x.push_back(r.seconds), t.y.push_back(r.rmsError);
        }
        bySamples.series.push_back(s);
        byTime.series.push_back(t);
        if (!c.runs.empty())
            bySamples.series.push_back(report::slopeLine("N^-1/2 (" + c.scene + ")", -0.5, 1, c.runs.front().rmsError,
                                                         1, c.runs.back().samples, colours[i]));
    }
    bySamples.notes.push_back("furnace: against its closed form");
    bySamples.notes.push_back("ball-on-floor: against 8x the most paths");
    report::writeChartsPng({bySamples, byTime}, 2, png);
    section->files.push_back(png);
    return section;
}

void printGlobalSection(const GlobalSection& s, std::ostream& out) {
    out << "\nglobal: the estimator beyond the local model, RMS error against paths per pixel (one pass, " << s.threads
        << " threads; slope of log error against log N, expected -0.5)\n";
    char line[200];
    std::snprintf(line, sizeof line, "  %-14s %-26s %10s %10s %6s %10s %8s\n", "scene", "reference", "N = 1",
                  "largest N", "N", "seconds", "slope");
    out << line;
    for (const GlobalCurve& c : s.curves) {
        if (c.runs.empty()) continue;
        std::snprintf(line, sizeof line, "  %-14s %-26s %10.2e %10.2e %6d %10.3f %+8.2f\n", c.scene.c_str(),
                      c.reference.c_str(), c.runs.front().rmsError, c.runs.back().rmsError, c.runs.back().samples,
                      c.runs.back().seconds, c.slope);
        out << line;
    }
    out << "wrote";
    for (const std::string& f : s.files) out << " " << f;
    out << "\n";
}

}  // namespace lightlab::bench
