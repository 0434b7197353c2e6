// gradeSubmission: the pipeline of one exercise (build, then one process per check) on a small pool
// of threads. Points come only from a report that is complete (it ends with this run's nonce and
// holds every case); the exit status of the program is never trusted.
#include "lightlab_grading/grade.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "case_protocol.hpp"
#include "lightlab_grading/build.hpp"
#include "lightlab_grading/checks.hpp"
#include "lightlab_grading/hints.hpp"
#include "lightlab_grading/process.hpp"

namespace lightlab::grading {

namespace fs = std::filesystem;
namespace proto = protocol;

double ExerciseResult::score() const {
    double s = 0;
    for (const CheckResult& c : checks) s += c.score;
    return s;
}
double ExerciseResult::maxScore() const {
    double s = 0;
    for (const CheckResult& c : checks)
        if (c.ran) s += c.maxScore;
    return s;
}
double GradeReport::score() const {
    double s = 0;
    for (const ExerciseResult& e : exercises) s += e.score();
    return s;
}
double GradeReport::maxScore() const {
    double s = 0;
    for (const ExerciseResult& e : exercises) s += e.maxScore();
    return s;
}
double GradeReport::possibleScore() const {
    double s = 0;
    for (const ExerciseResult& e : exercises) s += e.info.points.total();
    return s;
}

namespace {

constexpr std::size_t kOutputLimit = 4 * 1024 * 1024;
constexpr int kDetailedFailures = 3;

std::string makeNonce() {
    std::random_device device;
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%08x%08x%08x%08x", device(), device(), device(), device());
    return buffer;
}

/// What one exercise program reported.
struct CaseOutcome {
    bool begun = false, finished = false;
    std::vector<double> values;
    std::string exceptionKind, exceptionMessage;
};

struct Report {
    bool headerOk = false, complete = false;
    std::map<long, CaseOutcome> cases;
    long lastBegun = -1;
    std::string error;
};

Report parseReport(const std::string& path, const std::string& exerciseId, const std::string& nonce,
                   std::size_t count) {
    Report report;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        const auto fields = proto::splitFields(line, line.rfind("x ", 0) == 0 ? 4 : 0);
        if (fields.empty()) continue;
        if (fields[0] == proto::kReportMagic) {
            report.headerOk = fields.size() == 3 && fields[2] == exerciseId;
        } else if (fields[0] == "b" && fields.size() == 2) {
            report.lastBegun = std::atol(fields[1].c_str());
            report.cases[report.lastBegun].begun = true;
        } else if (fields[0] == "o" && fields.size() >= 3) {
            CaseOutcome& c = report.cases[std::atol(fields[1].c_str())];
            const std::size_t n = std::strtoul(fields[2].c_str(), nullptr, 10);
            if (fields.size() != 3 + n) continue;
            c.values.resize(n);
            bool ok = true;
            for (std::size_t i = 0; i < n; ++i) ok = proto::parseNumber(fields[3 + i], c.values[i]) && ok;
            c.finished = ok;
        } else if (fields[0] == "x" && fields.size() >= 3) {
            CaseOutcome& c = report.cases[std::atol(fields[1].c_str())];
            c.finished = true;
            c.exceptionKind = fields[2];
            c.exceptionMessage = fields.size() > 3 ? fields[3] : "";
        } else if (fields[0] == "error") {
            report.error = line.substr(6);
        } else if (fields[0] == "end" && fields.size() == 3) {
            report.complete = fields[1] == nonce && std::strtoul(fields[2].c_str(), nullptr, 10) == count;
        }
    }
    return report;
}

std::string indent(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) out += prefix + line + "\n";
    return out;
}

/// The failure message of one case: input, expected, got, hint.
std::string describeFailure(const ExerciseChecks& checks, const Case& c, const std::string& got,
                            const std::string& expected, const std::string& hint) {
    std::string s = "  case \"" + c.name + "\"\n";
    s += "    input:    " + checks.describeInput(c) + "\n";
    s += "    expected: " + expected + "\n";
    s += "    got:      " + got + "\n";
    if (!hint.empty()) s += "    hint:     " + hint + "\n";
    return s;
}

struct RunSetup {
    const GraderConfig* config;
    const Manifest* manifest;
    const GradeOptions* options;
    fs::path workDir;
    double timeLimit;
    const CompileSandbox* sandbox = nullptr;  ///< as root: compile as nobody in a copy (build.hpp)
};

/// Run one check (a set of cases) in a fresh process and judge it.
CheckResult runCheck(const RunSetup& setup, const ExerciseInfo& info, const ExerciseChecks& checks,
                     const std::string& program, CheckKind kind, const std::vector<Case>& cases, double points) {
    CheckResult result;
    result.kind = kind;
    result.name = kind == CheckKind::EdgeCases ? "edge cases"
                                               : (kind == CheckKind::RandomInputs ? "random inputs" : "hidden checks");
    result.maxScore = points;
    result.ran = true;
    result.cases = int(cases.size());
    const auto start = std::chrono::steady_clock::now();

    const fs::path dir = setup.workDir / (info.id + "-" +
                                          (kind == CheckKind::EdgeCases      ? "edge"
                                           : kind == CheckKind::RandomInputs ? "random"
                                                                             : "hidden"));
    fs::create_directories(dir);
    const std::string nonce = makeNonce();
    {
        std::ofstream inputs(dir / "inputs.txt");
        inputs << proto::kInputsMagic << " " << proto::kVersion << "\nexercise " << info.id << "\nnonce " << nonce
               << "\ncases " << cases.size() << "\n";
        for (std::size_t i = 0; i < cases.size(); ++i) {
            inputs << "c " << i << " " << cases[i].in.size();
            for (double v : cases[i].in) inputs << " " << proto::formatNumber(v);
            inputs << "\n";
        }
    }
    // Under root (Gradescope) the program runs as nobody (process.hpp), from a copy in a folder of its
    // own that nobody owns: nothing else is writable for it, the cache included.
    fs::path executable = program;
    const bool asNobody = geteuid() == 0 && setup.options->dropPrivileges;
    if (asNobody) {
        executable = dir / "exercise-program";
        copyProgram(program, executable.string());
        chmod(dir.c_str(), 0755);
        if (chown(dir.c_str(), 65534, 65534) != 0) { /* then it runs as root in a root-owned folder */
        }
    }
    const fs::path reportPath = dir / "report.txt";

    ProcessLimits limits;
    limits.wallSeconds = setup.timeLimit;
    limits.cpuSeconds = setup.timeLimit;
    limits.addressSpaceBytes = setup.options->checkAddressSpaceBytes;
    limits.fileSizeBytes = setup.options->checkFileSizeBytes;
    limits.outputLimitBytes = kOutputLimit;
    limits.outputKeepBytes = 8 * 1024;
    limits.dropPrivileges = asNobody;
    const ProcessResult run =
        runProcess({executable.string(), (dir / "inputs.txt").string(), reportPath.string()}, dir.string(), limits);
    const Report report = parseReport(reportPath.string(), info.id, nonce, cases.size());
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    auto caseName = [&](long index) -> std::string {
        if (index < 0 || index >= long(cases.size())) return "";
        return "case \"" + cases[std::size_t(index)].name +
               "\" (input: " + checks.describeInput(cases[std::size_t(index)]) + ")";
    };
    const std::string printed = run.output.empty()
                                    ? ""
                                    : "What it printed (first " + std::to_string(run.output.size()) + " bytes):\n" +
                                          indent(proto::oneLine(run.output, 2000), "    ");
    if (!run.started || !run.startError.empty()) {
        result.summary =
            "the grader could not start the exercise program (a grader error, not yours): " + run.startError;
        return result;
    }
    if (run.timedOut) {
        result.summary = "did not finish within " + proto::formatNumber(setup.timeLimit, 3) + " s (an endless loop?)";
        result.details = report.lastBegun >= 0 ? "It was computing " + caseName(report.lastBegun) + ".\n" : "";
        return result;
    }
    if (run.outputExceeded) {
        result.summary = "printed more than " + std::to_string(kOutputLimit / (1024 * 1024)) +
                         " MiB and was stopped: "
                         "remove debug output from your function";
        result.details = printed;
        return result;
    }
    if (!report.complete) {
        if (run.signal != 0) {
            result.summary = "crashed with " + describeSignal(run.signal);
            result.details =
                report.lastBegun >= 0
                    ? "It was computing " + caseName(report.lastBegun) + ".\n"
                    : "It crashed before the first case (in a global or static variable's initialisation?).\n";
        } else {
            result.summary = "stopped before its report was complete (exit status " + std::to_string(run.exitCode) +
                             "): std::exit, std::quick_exit or std::abort inside your code ends the whole program";
            result.details = report.lastBegun >= 0 ? "It was computing " + caseName(report.lastBegun) + ".\n"
                                                   : "It stopped before the first case.\n";
            if (!report.error.empty()) result.details += "The exercise program said: " + report.error + "\n";
        }
        result.details += printed;
        return result;
    }

    // A complete report: judge every case.
    int notImplemented = 0;
    HintTally tally;
    std::string failures;
    int shown = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto found = report.cases.find(long(i));
        std::string got, expected, hint;
        bool wrong = false, diagnosed = false;
        if (found == report.cases.end() || !found->second.finished) {
            wrong = true;
            got = "no result";
        } else if (!found->second.exceptionKind.empty()) {
            wrong = true;
            if (found->second.exceptionKind == proto::kNotImplemented) ++notImplemented;
            got = found->second.exceptionKind == proto::kNotImplemented ? "threw NotImplemented"
                                                                        : "threw " + found->second.exceptionMessage;
            hint = found->second.exceptionKind == proto::kNotImplemented
                       ? "the stub still throws NotImplemented: replace the throw with your implementation"
                       : "your function must not throw: handle this input (see the edge cases in its doc comment)";
            diagnosed = true;
        } else {
            const Verdict verdict = checks.judge(cases[i], found->second.values);
            if (!verdict.pass) {
                wrong = true;
                got = checks.describeOutput(found->second.values);
                expected = checks.describeOutput(verdict.expected);
                diagnosed = verdict.diagnosed;
                hint = diagnosed ? verdict.hint
                                 : fallbackHint(verdict.hint, checks.describeInput(cases[i]), expected, got);
            }
        }
        if (!wrong) continue;
        ++result.wrong;
        tally.add(hint, diagnosed);
        if (expected.empty()) {
            // The expected value of a case that threw: ask the checks with an impossible output.
            const Verdict verdict = checks.judge(cases[i], {});
            expected = checks.describeOutput(verdict.expected);
        }
        if (shown++ < kDetailedFailures) failures += describeFailure(checks, cases[i], got, expected, hint);
    }
    if (notImplemented == int(cases.size())) {
        result.summary = "not implemented yet";
        return result;
    }
    if (result.wrong == 0) {
        result.passed = true;
        result.score = points;
        result.summary = std::to_string(cases.size()) + " of " + std::to_string(cases.size()) + " cases right";
        return result;
    }
    result.summary = std::to_string(result.wrong) + " of " + std::to_string(cases.size()) + " cases wrong";
    // The diagnosis that explains most failures first: usually one misconception explains them all.
    // A fallback never appears there (hints.hpp).
    result.summary += tally.summaryTail();
    result.likely = tally.likely();
    result.details = failures;
    if (result.wrong > kDetailedFailures)
        result.details += "  ... and " + std::to_string(result.wrong - kDetailedFailures) + " more wrong case(s)\n";
    if (!run.output.empty()) result.details += printed;
    return result;
}

std::vector<Case> randomCases(const ExerciseChecks& checks, std::uint64_t seed, int count) {
    // Each exercise draws its own sequence from the seed (FNV-1a of the id: the same on every machine).
    std::uint64_t idHash = 0xcbf29ce484222325ull;
    for (unsigned char ch : checks.id()) idHash = (idHash ^ ch) * 0x100000001b3ull;
    Random random(seed ^ idHash);
    std::vector<Case> cases;
    for (int i = 0; i < count; ++i) {
        Case c = checks.randomCase(random);
        c.name = "random #" + std::to_string(i + 1) + " (seed " + std::to_string(seed) + ")";
        cases.push_back(std::move(c));
    }
    return cases;
}

ExerciseResult gradeExercise(const RunSetup& setup, const ExerciseInfo& info) {
    ExerciseResult result;
    result.info = info;
    const GradeOptions& options = *setup.options;
    result.source = (fs::absolute(options.studentDir) / info.file).string();
    for (const std::string& replacement : options.replacements)
        if (fs::path(replacement).filename() == info.file) result.source = fs::absolute(replacement).string();

    const bool runHidden = hiddenChecksAvailable() && !options.visibleOnly;
    auto addCheck = [&](CheckKind kind, double points, bool ran) {
        CheckResult c;
        c.kind = kind;
        c.name = kind == CheckKind::EdgeCases ? "edge cases"
                                              : (kind == CheckKind::RandomInputs ? "random inputs" : "hidden checks");
        c.maxScore = points;
        c.ran = ran;
        result.checks.push_back(c);
    };
    auto failAll = [&](const std::string& problem, const std::string& details) {
        result.problem = problem;
        result.problemDetails = details;
        addCheck(CheckKind::EdgeCases, info.points.edge, true);
        addCheck(CheckKind::RandomInputs, info.points.random, true);
        addCheck(CheckKind::Hidden, info.points.hidden, runHidden);
        for (CheckResult& c : result.checks) c.summary = c.ran ? problem : "not run";
        if (!runHidden)
            result.checks.back().summary = hiddenChecksAvailable()
                                               ? "not run (--visible-only)"
                                               : "not in this copy (run by the course's autograder)";
    };

    const ExerciseChecks* checks = checksFor(info.id);
    if (!checks) {
        failAll("the grader has no checks for " + info.id + " (a grader error: please report it)", "");
        return result;
    }
    const BuildOutcome build =
        buildExercise(*setup.config, *setup.manifest, info, result.source, options.cacheDir, setup.sandbox);
    result.buildSeconds = build.seconds;
    result.objectFromCache = build.objectFromCache;
    if (build.stage != BuildStage::Ok) {
        const char* problem = build.stage == BuildStage::MissingFile          ? "file missing"
                              : build.stage == BuildStage::UsesCore           ? "uses core's implementation: 0 points"
                              : build.stage == BuildStage::CallsOtherExercise ? "calls another exercise's function"
                              : build.stage == BuildStage::CompileError       ? "does not compile"
                              : build.stage == BuildStage::LinkError          ? "does not link"
                                                                              : "grader error";
        failAll(problem, build.message);
        return result;
    }
    if (!build.compilerOutput.empty()) result.compilerWarnings = build.compilerOutput;

    result.checks.push_back(
        runCheck(setup, info, *checks, build.executable, CheckKind::EdgeCases, checks->edgeCases(), info.points.edge));
    result.checks.push_back(runCheck(setup, info, *checks, build.executable, CheckKind::RandomInputs,
                                     randomCases(*checks, kVisibleSeed, kVisibleRandomCases), info.points.random));
    if (runHidden) {
        std::vector<Case> hidden = hiddenEdgeCases(info.id);
        for (std::uint64_t seed : hiddenSeeds()) {
            std::vector<Case> more = randomCases(*checks, seed, kHiddenRandomCasesPerSeed);
            hidden.insert(hidden.end(), more.begin(), more.end());
        }
        result.checks.push_back(
            runCheck(setup, info, *checks, build.executable, CheckKind::Hidden, hidden, info.points.hidden));
    } else {
        addCheck(CheckKind::Hidden, info.points.hidden, false);
        result.checks.back().summary =
            hiddenChecksAvailable() ? "not run (--visible-only)" : "not in this copy (run by the course's autograder)";
    }
    bool allNotImplemented = true;
    for (const CheckResult& c : result.checks)
        if (c.ran && c.summary != "not implemented yet") allNotImplemented = false;
    if (allNotImplemented) result.problem = "not implemented yet";
    return result;
}

}  // namespace

GradeReport gradeSubmission(const GraderConfig& config, const Manifest& manifest, const GradeOptions& givenOptions) {
    const auto start = std::chrono::steady_clock::now();
    // Every path absolute: the exercise programs run in folders of their own.
    GradeOptions options = givenOptions;
    if (!options.cacheDir.empty()) options.cacheDir = fs::absolute(options.cacheDir).string();
    if (!options.workDir.empty()) options.workDir = fs::absolute(options.workDir).string();
    GradeReport report;
    report.studentDir = options.studentDir;
    report.course = manifest.course;
    report.hiddenAvailable = hiddenChecksAvailable();
    report.hiddenIncluded = report.hiddenAvailable && !options.visibleOnly;
    if (options.cacheDir.empty()) throw std::runtime_error("no cache folder given");
    fs::create_directories(options.cacheDir);

    fs::path workDir = options.workDir;
    bool temporary = false;
    if (workDir.empty()) {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/lightlab-grade-XXXXXX";
        if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a work folder under " + pattern);
        workDir = pattern;
        temporary = true;
    } else {
        fs::create_directories(workDir);
    }
    if (geteuid() == 0) chmod(workDir.c_str(), 0755);  // nobody must reach its run folders

    const std::optional<CompileSandbox> sandbox =
        prepareCompileSandbox(config, workDir.string(), options.dropPrivileges);
    RunSetup setup{&config,
                   &manifest,
                   &options,
                   workDir,
                   options.timeLimitSeconds > 0 ? options.timeLimitSeconds : manifest.timeLimitSeconds,
                   sandbox ? &*sandbox : nullptr};
    std::vector<const ExerciseInfo*> todo;
    for (const ExerciseInfo& info : manifest.exercises) {
        if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), info.id) == options.only.end())
            continue;
        todo.push_back(&info);
    }
    std::vector<ExerciseResult> results(todo.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < todo.size(); i = next++) results[i] = gradeExercise(setup, *todo[i]);
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, options.jobs); ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    report.exercises = std::move(results);
    if (temporary && !options.keepWorkDir) {
        std::error_code ignored;
        fs::remove_all(workDir, ignored);
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace lightlab::grading
