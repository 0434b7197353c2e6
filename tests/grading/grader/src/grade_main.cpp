// lightlab_grade: the grader program behind tests/grade. See docs/grading.md.
// Exit status: 0 whenever grading ran, whatever the score; 1 for bad input (STUDENT_DIR or a --replace
// file that does not exist); 2 for a wrong command line (usage on stderr); 3 when the grader itself
// failed (no configuration, no compiler). With --require-full ID it is 1 unless ID got all its points
// (for GitHub Classroom's pass/fail test steps). `--help` prints the usage on stdout, exit 0.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "lightlab_grading/checks.hpp"
#include "lightlab_grading/config.hpp"
#include "lightlab_grading/grade.hpp"
#include "lightlab_grading/manifest.hpp"
#include "lightlab_grading/platform_limits.hpp"
#include "lightlab_grading/reports.hpp"
#include "similarity.hpp"

namespace {

void usage(std::ostream& out) {
    out << "usage: lightlab_grade [STUDENT_DIR] --config FILE --cache DIR [--json FILE] [--junit FILE]\n"
           "                      [--replace FILE]... [--only exNN]... [--visible-only] [--time-limit SECONDS]\n"
           "                      [--jobs N] [--work DIR] [--keep-work] [--no-details] [--warnings] [--quiet]\n"
           "                      [--require-full exNN] [--no-privilege-drop] [--note FILE] [--platform NAME]\n"
           "  --platform NAME  the limits of local (default), github-classroom or gradescope\n"
           "                   (tests/grading/platforms/limits.json); --jobs overrides its number of jobs\n"
           "  --note FILE   text shown to the student before the scores (which file was taken from where)\n"
           "Normally run through tests/grade, which builds it and passes --config and --cache.\n";
}

[[noreturn]] void usageError(const std::string& message) {
    std::cerr << "lightlab_grade: " << message << "\n";
    usage(std::cerr);
    std::exit(2);
}

int wholeNumber(const std::string& option, const std::string& text, int lo, int hi) {
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
        usageError(option + " '" + text + "': expected a whole number from " + std::to_string(lo) + " to " +
                   std::to_string(hi));
    return v;
}

double seconds(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || v <= 0 || v > 3600)
        usageError(option + " '" + text + "': expected a number of seconds above 0, at most 3600");
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace lightlab::grading;
    std::vector<std::string> args(argv + 1, argv + argc);
    GradeOptions options;
    std::string configPath, jsonPath, junitPath, requireFull, notePath, platform = "local";
    int jobs = 0;
    bool quiet = false;
    TableOptions table;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) usageError(a + " needs a value");
            return args[++i];
        };
        if (a == "--config")
            configPath = value();
        else if (a == "--cache")
            options.cacheDir = value();
        else if (a == "--json")
            jsonPath = value();
        else if (a == "--junit")
            junitPath = value();
        else if (a == "--replace")
            options.replacements.push_back(value());
        else if (a == "--only")
            options.only.push_back(value());
        else if (a == "--visible-only")
            options.visibleOnly = true;
        else if (a == "--time-limit")
            options.timeLimitSeconds = seconds(a, value());
        else if (a == "--jobs")
            jobs = wholeNumber(a, value(), 1, 256);
        else if (a == "--work")
            options.workDir = value();
        else if (a == "--keep-work")
            options.keepWorkDir = true;
        else if (a == "--no-details")
            table.details = false;
        else if (a == "--warnings")
            table.warnings = true;
        else if (a == "--quiet")
            quiet = true;
        else if (a == "--require-full")
            requireFull = value();
        else if (a == "--no-privilege-drop")
            options.dropPrivileges = false;
        else if (a == "--note")
            notePath = value();
        else if (a == "--platform")
            platform = value();
        else if (a == "-h" || a == "--help") {
            usage(std::cout);
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            usageError("unknown option " + a);
        } else if (options.studentDir.empty()) {
            options.studentDir = a;
        } else {
            usageError("more than one STUDENT_DIR (" + options.studentDir + ", " + a + ")");
        }
    }
    if (configPath.empty()) usageError("--config FILE is missing");
    if (options.cacheDir.empty()) usageError("--cache DIR is missing");
    try {
        const GraderConfig config = loadConfig(configPath);
        const std::string limitsFile =
            (std::filesystem::path(config.repoRoot) / "tests/grading/platforms/limits.json").string();
        PlatformLimits limits;
        try {
            limits = loadPlatformLimits(limitsFile, platform);
        } catch (const std::invalid_argument& e) {
            usageError(std::string("--platform: ") + e.what());
        }
        options.jobs = jobs > 0 ? jobs : limits.jobs;
        options.checkAddressSpaceBytes = limits.checkAddressSpaceBytes;
        options.checkFileSizeBytes = limits.checkFileSizeBytes;
        const Manifest manifest = loadManifest(config.manifest);
        if (options.studentDir.empty())
            options.studentDir = (std::filesystem::path(config.repoRoot) / "exercises").string();
        if (!std::filesystem::is_directory(options.studentDir)) {
            std::cerr << "lightlab_grade: " << options.studentDir
                      << " is not a folder (expected the one holding ex01_*.cpp ...)\n";
            return 1;
        }
        for (const std::string& id : options.only)
            if (!manifest.find(id)) {
                std::cerr << "lightlab_grade: --only " << id << ": no such exercise in " << config.manifest << "\n";
                return 2;
            }
        for (const std::string& file : options.replacements)
            if (!std::filesystem::is_regular_file(file)) {
                std::cerr << "lightlab_grade: --replace " << file << ": no such file\n";
                return 1;
            }
        for (const std::string& file : options.replacements)
            if (!manifest.findByFile(std::filesystem::path(file).filename().string())) {
                std::cerr << "lightlab_grade: --replace " << file << ": its name is not one of the exercise files\n";
                return 2;
            }
        for (const ExerciseInfo& e : manifest.exercises)
            if (!checksFor(e.id))
                throw std::runtime_error(config.manifest + ": " + e.id + " has no checks in this grader");

        GradeReport report = gradeSubmission(config, manifest, options);
        if (!notePath.empty()) {
            std::ifstream note(notePath, std::ios::binary);
            if (!note) throw std::runtime_error("--note " + notePath + ": cannot read it");
            report.submissionNote.assign(std::istreambuf_iterator<char>(note), std::istreambuf_iterator<char>());
        }
        // Copies of core or a solution: for the instructor only (docs/grading.md#similarity).
        const SimilarityReferences references = loadSimilarityReferences(config.repoRoot);
        const std::vector<SimilarityFlag> flags = findSimilarities(references, report);
        if (!quiet) printScoreTable(std::cout, report, table);
        if (!quiet) printSimilarity(std::cout, references, flags);
        if (!jsonPath.empty())
            writeTextFile(jsonPath, gradescopeJsonWithSimilarity(gradescopeJson(report), references, flags));
        if (!junitPath.empty()) writeTextFile(junitPath, junitXml(report));
        if (!requireFull.empty()) {
            for (const ExerciseResult& e : report.exercises)
                if (e.info.id == requireFull) return e.score() == e.maxScore() && e.maxScore() > 0 ? 0 : 1;
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "lightlab_grade: the grader failed: " << e.what() << "\n";
        if (!jsonPath.empty()) {
            try {
                writeTextFile(jsonPath, gradescopeErrorJson(e.what()));
            } catch (...) {
            }
        }
        return 3;
    }
}
