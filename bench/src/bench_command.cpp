// lightlab bench [--quick] [--csv FILE] [--plot FILE.png] [--threads N] [--samples N] [--smoke] [SCENE.json ...]
// Run time against error for every path and variant, the naive baseline in the same run, and how
// the cost grows with lights and resolution (bench/README.md; CSV columns: docs/design.md#bench-csv).
#include "lightlab/bench/bench_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "bench_report.hpp"
#include "bench_scenes.hpp"
#include "fma_peak.hpp"
#include "global_section.hpp"
#include "lightlab/display.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/parallel.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/spectral/ciede2000.hpp"
#include "lightlab/spectral/spectral_shading.hpp"
#include "measure.hpp"
#include "naive_shader.hpp"
#include "photometry_section.hpp"
#include "spectral_bands.hpp"
#include "spectral_rate.hpp"

namespace lightlab::bench {

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    bool quick = false, smoke = false, growth = true;
    std::string csv = "lightlab-bench.csv", plot = "lightlab-bench.png";
    unsigned threads = 0;
    int samples = 0;
    std::vector<std::string> extraScenes;
};

void usage(std::ostream& out) {
    out << "usage: lightlab bench [--quick] [--csv FILE] [--plot FILE.png] [--threads N] [--samples N]\n"
           "                      [--no-growth] [--smoke] [SCENE.json ...]\n"
           "  --quick      S1 and its skip scenes, fewer samples (under a minute)\n"
           "  --csv FILE   the table (default lightlab-bench.csv; growth curves in FILE-growth.csv)\n"
           "  --plot FILE  error against time, log-log, with the Pareto front (default lightlab-bench.png;\n"
           "               the growth curves in FILE-growth.png)\n"
           "  --threads N  threads for the explained and fast paths (default: all cores)\n"
           "  --samples N  timing samples per measurement (the median is reported)\n"
           "  --smoke      tiny images, one sample: checks that everything runs (figures meaningless)\n"
           "  SCENE.json   more scenes to measure (exact variants, naive, explained)\n"
           "The run ends with the photometry studies (docs/photometry.md): their CSVs beside --csv FILE\n"
           "(FILE-photometry-*.csv), their pictures beside --plot FILE.png (FILE-photometry-*.png);\n"
           "then the estimator beyond the local model (docs/global.md#bench): FILE-global-convergence.csv\n"
           "and FILE-global-convergence.png (of --plot FILE.png).\n";
}

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Progress on stderr: one line rewritten in place on a terminal, a line per step otherwise.
class Progress {
public:
    explicit Progress(int total) : total_(total), tty_(isatty(2) != 0), start_(Clock::now()) {}
    void step(const std::string& what) {
        ++done_;
        char head[64];
        std::snprintf(head, sizeof head, "[%3d/%3d %5.1fs] ", done_, total_, secondsSince(start_));
        if (tty_)
            std::cerr << "\r\033[K" << head << what << std::flush;
        else
            std::cerr << head << what << "\n";
    }
    void finish() {
        if (tty_) std::cerr << "\r\033[K";
        std::cerr << "benchmark done in " << std::lround(secondsSince(start_)) << " s\n";
    }
    void addSteps(int n) { total_ += n; }

private:
    int total_, done_ = 0;
    bool tty_;
    Clock::time_point start_;
};

/// One fast-path variant to measure.
struct FastVariant {
    std::string name;
    fast::FastOptions options;
};

std::vector<FastVariant> fastVariantsFor(const std::string& scene, const Options& o) {
    auto exact = [&] {
        fast::FastOptions f;
        f.threads = o.threads;
        return f;
    };
    auto with = [&](const std::string& variant) {
        fast::FastOptions f = exact();
        f.approx = *fast::parseVariant(variant);
        return f;
    };
    std::vector<FastVariant> v{{"exact", exact()}};
    auto add = [&](const std::string& name, fast::FastOptions f) { v.push_back({name, std::move(f)}); };
    auto target = [&](const std::string& t) {
        fast::FastOptions f = exact();
        f.simdTarget = t;
        return f;
    };
    fast::FastOptions noSkips = exact(), noCulling = exact(), oneThread = exact();
    noSkips.planSkips = false;
    noCulling.cullTiles = false;
    oneThread.threads = 1;
    if (scene == "S1") {
        add("exact-avx2", target("avx2"));
        add("exact-sse4", target("sse4"));
        if (!o.quick) add("exact-emu128", target("emu128"));
        add("exact-1thread", oneThread);
        add("exact-noculling", noCulling);
        add("exact-noskips", noSkips);
        for (const std::string& name : fast::variantNames())
            if (name != "exact") add(name, with(name));
    } else if (scene == "S1-matte" || scene == "S1-directional") {
        add("exact-noskips", noSkips);
        if (scene == "S1-directional") add("exact-avx2", target("avx2"));
    } else if (scene == "S1-fractional") {
        add("fast-pow", with("fast-pow"));
        add("rsqrt+fast-pow", with("rsqrt+fast-pow"));
    }
    return v;
}

/// The explained path in float (its other instantiation) over a buffer, on all threads.
void shadeBufferExplainedFloat(const Scene& scene, const HitBuffer& hits, std::vector<Color>& out, unsigned threads) {
    out.assign(hits.pixels.size(), scene.background);
    parallelFor(
        hits.pixels.size(), 4096,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const PixelHit& px = hits.pixels[i];
                if (!px.hit()) continue;
                const SurfacePointT<float> point{Vec3F(px.position), Vec3F(px.normal),
                                                 scene.objects[std::size_t(px.object)].material};
                out[i] = Color(termOf(shadeExplained(scene, point), Term::Total));
            }
        },
        threads);
}

/// Samples per measurement: the fast path (each sample ≥ fastSampleSeconds of frames), the naive
/// baseline (the speed-ups' denominator, so never a single run), the explained path (~0.5 s a frame).
struct Budget {
    int fastSamples, slowSamples, explainedSamples;
    double fastSampleSeconds;
};

Budget budgetFor(const Options& o) {
    Budget b{15, 5, 5, 0.04};
    if (o.quick) b = {5, 3, 1, 0.015};
    if (o.smoke) b = {1, 1, 1, 0.0};
    if (o.samples > 0) b.fastSamples = b.slowSamples = b.explainedSamples = o.samples;
    return b;
}

/// Everything measured on one scene.
void measureScene(const BenchScene& bs, const Options& o, Report& report, Progress& progress) {
    const Scene scene = loadScene(bs.path);
    const Budget budget = budgetFor(o);
    const unsigned threads = o.threads ? o.threads : workerThreadCount();
    int width = scene.width, height = scene.height;
    if (o.smoke) width = height = 64;

    progress.step(bs.name + ": hit buffer and double reference");
    const auto t0 = Clock::now();
    const HitBuffer hits = traceHitBuffer(scene, width, height);
    const double hitSeconds = secondsSince(t0);
    const std::vector<std::uint8_t> edges = coneEdgePixels(scene, hits);
    // The reference, timed: in --quick its one run is also the explained double row's one sample.
    std::vector<Color> reference;
    std::vector<std::uint8_t> referenceRgba;
    const Timing referenceTiming = timeFrames(
        [&] {
            shadeBufferExplained(scene, hits, Term::Total, reference);
            referenceRgba = toRgba8(scene, hits, reference, Term::Total);
        },
        1, 0, /*warmUp=*/false);

    SceneFacts facts;
    facts.name = bs.name;
    facts.why = bs.why;
    facts.width = width;
    facts.height = height;
    facts.coveredPixels = hits.coveredPixels();
    facts.lights = scene.lights.size();
    facts.hitBufferSeconds = hitSeconds;
    report.scenes.push_back(facts);

    auto row = [&](const std::string& path, const std::string& variant, const std::string& simd, unsigned rowThreads,
                   const Timing& t, const std::vector<Color>& linear, const std::vector<std::uint8_t>& rgba) {
        Row r;
        r.scene = bs.name;
        r.path = path;
        r.variant = variant;
        r.simd = simd;
        r.threads = rowThreads;
        r.width = width;
        r.height = height;
        r.coveredPixels = facts.coveredPixels;
        r.lights = facts.lights;
        r.timing = t;
        r.accuracy = measureAccuracy(hits, edges, reference, referenceRgba, linear, rgba);
        report.rows.push_back(r);
        return report.rows.size() - 1;
    };

    // The explained path, double: the reference itself (its error is 0 by definition).
    progress.step(bs.name + ": explained, double");
    std::vector<Color> linear;
    std::vector<std::uint8_t> rgba;
    // The benchmark scenes get every row; the presets (many, some with area lights the explained
    // path samples slowly) get the reference run as their explained timing and no float row.
    const bool benchScene = bs.why.rfind("lecture preset", 0) != 0 && bs.why.rfind("given on", 0) != 0;
    Timing t = referenceTiming;
    if (budget.explainedSamples > 1 && benchScene)
        t = timeFrames(
            [&] {
                shadeBufferExplained(scene, hits, Term::Total, linear);
                rgba = toRgba8(scene, hits, linear, Term::Total);
            },
            budget.explainedSamples, 0);
    row("explained", "double", "scalar", threads, t, reference, referenceRgba);

    progress.step(bs.name + ": explained, float");
    // The float instantiation and the naive loop know RGB only: a scene with spectra has no such rows.
    if (isSpectral(scene)) report.notes.push_back(bs.name + ": no explained-float or naive row: they shade RGB only");
    if (((!o.quick && benchScene) || bs.name == "S1") && !isSpectral(scene)) {
        t = timeFrames(
            [&] {
                shadeBufferExplainedFloat(scene, hits, linear, threads);
                rgba = toRgba8(scene, hits, linear, Term::Total);
            },
            budget.explainedSamples, 0, !o.quick);
        row("explained", "float", "scalar", threads, t, linear, rgba);
    }

    progress.step(bs.name + ": naive");
    if (isSpectral(scene)) {
    } else if (naiveSupports(scene)) {
        t = timeFrames(
            [&] {
                shadeNaive(scene, hits, linear);
                rgba = toRgba8(scene, hits, linear, Term::Total);
            },
            budget.slowSamples, 0, !o.quick);
        row("naive", "float", "scalar", 1, t, linear, rgba);
    } else {
        report.notes.push_back(
            bs.name + ": no naive row: the scene has goniometric or area lights, which the naive loop does not know");
    }

    for (const FastVariant& v : fastVariantsFor(bs.name, o)) {
        progress.step(bs.name + ": fast " + v.name);
        if (!v.options.simdTarget.empty() &&
            fast::resolveSimdTarget(v.options.simdTarget).name != v.options.simdTarget) {
            report.notes.push_back(bs.name + ": no " + v.name + " row: this CPU has no " + v.options.simdTarget);
            continue;
        }
        fast::FastRenderer renderer(v.options);
        const auto p0 = Clock::now();
        renderer.setGeometry(hits);
        const double prepareSeconds = secondsSince(p0);
        t = timeFrames([&] { renderer.shadeRgba8(scene, Term::Total, rgba); }, budget.fastSamples,
                       budget.fastSampleSeconds);
        const fast::FrameReport stats = renderer.lastFrame();
        renderer.shadeLinear(scene, Term::Total, linear);
        const std::size_t k = row("fast", v.name, stats.simdTarget, stats.threads, t, linear, rgba);
        Row& r = report.rows[k];
        r.prepareSeconds = prepareSeconds;
        const std::size_t pairs = stats.lightSpansShaded + stats.lightSpansCulled;
        r.culledFraction = pairs ? double(stats.lightSpansCulled) / double(pairs) : 0;
        if (bs.name == "S1" && v.name == "exact") report.planLines = renderer.lastPlan().describe(scene);
    }
}

/// Seconds per frame against the number of lights and the resolution.
void measureGrowth(const Options& o, Report& report, Progress& progress) {
    const Scene s1 = loadScene((std::filesystem::path(benchDirectory()) / "S1.json").string());
    const Budget budget = budgetFor(o);
    const std::vector<int> lightCounts = o.smoke ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
    const std::vector<int> sizes = o.smoke ? std::vector<int>{32, 64} : std::vector<int>{256, 512, 1024, 2048};
    const bool naive = !o.quick;

    auto measure = [&](const std::string& kind, const Scene& scene, int size, const HitBuffer& hits,
                       double hitSeconds) {
        for (int variant = 0; variant < (naive ? 3 : 2); ++variant) {
            GrowthRow g;
            g.kind = kind;
            g.lights = int(scene.lights.size());
            g.width = g.height = size;
            g.coveredPixels = hits.coveredPixels();
            g.hitBufferSeconds = hitSeconds;
            std::vector<std::uint8_t> rgba;
            if (variant < 2) {
                fast::FastOptions f;
                f.threads = variant == 0 ? o.threads : 1;
                fast::FastRenderer renderer(f);
                const auto p0 = Clock::now();
                renderer.setGeometry(hits);
                g.prepareSeconds = secondsSince(p0);
                g.timing = timeFrames([&] { renderer.shadeRgba8(scene, Term::Total, rgba); }, budget.fastSamples,
                                      budget.fastSampleSeconds);
                g.path = "fast";
                g.variant = "exact";
                g.threads = renderer.lastFrame().threads;
            } else {
                std::vector<Color> linear;
                g.timing = timeFrames(
                    [&] {
                        shadeNaive(scene, hits, linear);
                        rgba = toRgba8(scene, hits, linear, Term::Total);
                    },
                    std::min(budget.slowSamples, 3), 0);
                g.path = "naive";
                g.variant = "float";
                g.threads = 1;
            }
            report.growth.push_back(g);
        }
    };

    const int lightSize = o.smoke ? 64 : 512;
    const HitBuffer hits512 = traceHitBuffer(s1, lightSize, lightSize);
    for (int count : lightCounts) {
        progress.step("growth: " + std::to_string(count) + " lights at " + std::to_string(lightSize) + "^2");
        measure("lights", withLights(s1, count), lightSize, hits512, 0);
    }
    for (int size : sizes) {
        progress.step("growth: S1 at " + std::to_string(size) + "^2");
        const auto t0 = Clock::now();
        const HitBuffer hits = traceHitBuffer(s1, size, size);
        measure("resolution", s1, size, hits, secondsSince(t0));
    }
}

std::string stemWith(const std::string& file, const std::string& suffix) {
    const std::filesystem::path p(file);
    return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

std::string conditions() {
    std::ostringstream os;
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    double load[3] = {0, 0, 0};
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = load[1] = load[2] = -1;
        std::fclose(f);
    }
    // The processor: figures from different CPUs are not comparable (bench/README.md's reference
    // points were measured on another kind of machine).
    std::string cpu = "unknown CPU";
    if (std::ifstream info("/proc/cpuinfo"); info) {
        for (std::string line; std::getline(info, line);) {
            if (line.rfind("model name", 0) != 0) continue;
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos) cpu = line.substr(line.find_first_not_of(' ', colon + 1));
            break;
        }
    }
    char text[512];
    std::snprintf(text, sizeof text, "%s, %s, %u hardware threads, load average %.2f %.2f %.2f", date, cpu.c_str(),
                  std::thread::hardware_concurrency(), load[0], load[1], load[2]);
    return text;
}

}  // namespace

int benchCommand(const std::vector<std::string>& args) {
    Options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](const std::string& flag) -> std::string {
            if (i + 1 >= args.size()) throw InputError("command line", flag, "needs a value");
            return args[++i];
        };
        auto positiveInt = [&](const std::string& flag) {
            const std::string v = value(flag);
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (end == v.c_str() || *end != 0 || n < 1 || n > 4096)
                throw InputError("command line", flag, "'" + v + "' is not a whole number from 1 to 4096");
            return int(n);
        };
        if (a == "--quick")
            o.quick = true;
        else if (a == "--smoke")
            o.smoke = o.quick = true;
        else if (a == "--no-growth")
            o.growth = false;
        else if (a == "--csv")
            o.csv = value(a);
        else if (a == "--plot")
            o.plot = value(a);
        else if (a == "--threads")
            o.threads = unsigned(positiveInt(a));
        else if (a == "--samples")
            o.samples = positiveInt(a);
        else if (a == "--help" || a == "-h") {
            usage(std::cout);
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            std::cerr << "error: unknown option '" << a << "'\n";
            usage(std::cerr);
            return 2;
        } else {
            o.extraScenes.push_back(a);
        }
    }

    Report report;
    report.conditions = conditions();
    std::vector<BenchScene> scenes = benchmarkScenes();
    if (!o.quick)
        for (const PresetInfo& p : listPresets()) scenes.push_back({p.name, p.path, "lecture preset"});
    for (const std::string& file : o.extraScenes)
        scenes.push_back({std::filesystem::path(file).stem().string(), file, "given on the command line"});
    for (const BenchScene& s : scenes) loadScene(s.path);  // bad input fails before minutes of work

    int steps = 0;
    for (const BenchScene& s : scenes) steps += 4 + int(fastVariantsFor(s.name, o).size());
    steps += o.growth ? (o.smoke ? 4 : 11) : 0;
    Progress progress(steps + 1);
    std::cerr << "lightlab bench"
              << (o.smoke   ? " --smoke"
                  : o.quick ? " --quick"
                            : "")
              << ": " << scenes.size() << " scenes; medians of " << budgetFor(o).fastSamples << " samples (fast path), "
              << budgetFor(o).slowSamples << " (naive), " << budgetFor(o).explainedSamples << " (explained)\n";
    for (const BenchScene& s : scenes) measureScene(s, o, report, progress);
    if (o.growth) measureGrowth(o, report, progress);
    progress.addSteps(1);
    progress.step("S1-spectral: band widths and the RGB model against 1 nm");
    report.bands = measureBandWidths((std::filesystem::path(benchDirectory()) / "S1-spectral.json").string(),
                                     o.smoke ? 64 : 256, o.smoke ? 1 : 3);
    progress.addSteps(1);
    progress.step("S1-spectral against S1: fast exact, timed in alternating pairs");
    report.spectralRate = measureSpectralRate(benchDirectory(), o.smoke ? 64 : 0, o.threads,
                                              o.smoke   ? 2
                                              : o.quick ? 15
                                                        : 31,
                                              o.smoke ? 0 : 0.1);
    progress.step("arithmetic bound: peak FMA throughput");
    const FmaPeak peak = measureFmaPeak(o.threads ? o.threads : workerThreadCount(), o.smoke ? 0.02 : 0.3);
    report.peakFlopsPerSecond = peak.flopsPerSecond;
    report.peakThreads = peak.threads;
    report.peakTarget = peak.target;
    // One thread alone too: whether the threads really have FMA units of their own (two vCPUs of a
    // virtual machine may be two hyperthreads of one core).
    report.peakFlopsOneThread =
        peak.threads > 1 ? measureFmaPeak(1, o.smoke ? 0.02 : 0.3).flopsPerSecond : peak.flopsPerSecond;
    progress.addSteps(1);
    progress.step("divider bound: square roots and divisions per second");
    const DividerPeak divider = measureDividerPeak(peak.threads, o.smoke ? 0.02 : 0.3);
    report.sqrtLanesPerSecond = divider.sqrtLanesPerSecond;
    report.divLanesPerSecond = divider.divLanesPerSecond;
    progress.addSteps(1);
    progress.step("photometry: area-light estimators and table interpolation");
    const auto photometry = measurePhotometrySection({o.quick, o.smoke, o.csv, o.plot});
    progress.addSteps(1);
    progress.step("global: the estimator's error against paths and time");
    const auto globalSection = measureGlobalSection({o.quick, o.smoke, o.threads, o.csv, o.plot});
    progress.finish();

    report.computeSpeedups();
    report.printTable(std::cout);
    report.writeCsv(o.csv);
    std::cout << "wrote " << o.csv;
    if (!report.growth.empty()) {
        report.writeGrowthCsv(stemWith(o.csv, "-growth"));
        std::cout << " and " << stemWith(o.csv, "-growth");
    }
    std::cout << "\n";
    report.writePlots(o.plot, stemWith(o.plot, "-growth"));
    writeBandCsv(stemWith(o.csv, "-spectral"), report.bands);
    writeBandPlot(stemWith(o.plot, "-spectral"),
                  "S1-spectral: band widths and the RGB model against 1 nm (" + report.conditions.substr(0, 10) + ")",
                  report.bands);
    std::cout << "wrote " << stemWith(o.csv, "-spectral") << " and " << stemWith(o.plot, "-spectral") << "\n";
    std::cout << "wrote " << o.plot << (report.growth.empty() ? "" : " and " + stemWith(o.plot, "-growth")) << "\n";
    printPhotometrySection(*photometry, std::cout);
    printGlobalSection(*globalSection, std::cout);
    return 0;
}

}  // namespace lightlab::bench
