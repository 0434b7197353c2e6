// lightlab_grading_check: the checks of the checks (ctest, tests/grading/CMakeLists.txt). Grades a
// submission with the grader library and asserts what the result must be, e.g. that a deliberately
// wrong implementation loses points in its own exercise and nowhere else, with the right hint.
//
//   lightlab_grading_check --config C --cache D STUDENT_DIR [--replace FILE] [--time-limit S] EXPECTATION
//   EXPECTATION: --expect-total N | --expect-full | --expect-all-zero | --expect-loses ID | --expect-zero ID
//                [--expect-message TEXT]   (the exercise's messages contain TEXT, case-insensitive)
//                [--expect-diagnosis]      (TEXT is in the "most likely" diagnosis of a failing check)
//                [--expect-no-diagnosis]   (no failing check names a diagnosis; every hint says it is a fallback)
//                [--expect-copy ID FILE | --expect-no-copies ID]   (what the similarity check flags)
//   or, for files tests/grade wrote:   --check-json FILE --check-junit FILE --expect-total N
//       [--secret FILE]... [--expect-visible TEXT]... (no line of FILE, and TEXT, in what a student sees)
//   or --compare-docs STUBS SOLUTIONS (same doc comments), --check-classroom WORKFLOW (points as the manifest),
//   --scan-handout DIR (no body of core's formulas or of a solution in an exported handout)
// Exit 0 when every expectation holds; else 1 with the reason and the score table.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "lightlab_grading/config.hpp"
#include "lightlab_grading/grade.hpp"
#include "lightlab_grading/manifest.hpp"
#include "lightlab_grading/reports.hpp"
#include "similarity.hpp"

namespace {

using namespace lightlab::grading;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::string allText(const ExerciseResult& e) {
    std::string s = e.problem + "\n" + e.problemDetails + "\n";
    for (const CheckResult& c : e.checks) s += c.summary + "\n" + c.details + "\n";
    return s;
}

bool full(const ExerciseResult& e) { return e.maxScore() > 0 && e.score() == e.maxScore(); }

/// --expect-diagnosis: some failing check's diagnosis (not a case's note) contains `message`.
bool diagnosed(const ExerciseResult& e, const std::string& message) {
    for (const CheckResult& c : e.checks)
        if (!c.passed && !c.likely.empty() && lower(c.likely).find(message) != std::string::npos) return true;
    return false;
}

/// --expect-no-diagnosis: no failing check names a mistake, its summary says so, and each hint shown
/// says that it is a fallback and states input, expected and got. Empty when that holds, else why not.
std::string undiagnosedProblem(const ExerciseResult& e) {
    for (const CheckResult& c : e.checks) {
        if (c.passed || !c.ran) continue;
        if (!c.likely.empty() || c.summary.find("most likely") != std::string::npos)
            return c.name + " names a mistake no check recognised: " + c.summary;
        if (c.summary.find("no known mistake") == std::string::npos)
            return c.name + "'s summary does not say that no known mistake matched: " + c.summary;
        std::istringstream lines(c.details);
        int hints = 0;
        for (std::string line; std::getline(lines, line);) {
            const std::size_t at = line.find("hint:");
            if (at == std::string::npos) continue;
            ++hints;
            for (const char* part : {"fallback, not a diagnosis", "For input ", "the reference gives ", "returned "})
                if (line.find(part) == std::string::npos)
                    return c.name + ": a hint without \"" + part + "\": " + line.substr(at);
        }
        if (hints == 0) return c.name + " shows no hint: " + c.details;
    }
    return "";
}

int failWith(const std::string& why, const GradeReport* report) {
    std::cerr << "EXPECTATION FAILED: " << why << "\n\n";
    if (report) printScoreTable(std::cerr, *report);
    return 1;
}

int checkFiles(const std::string& jsonPath, const std::string& junitPath, double expectTotal) {
    std::ifstream in(jsonPath);
    if (!in) return failWith("no results file " + jsonPath, nullptr);
    nlohmann::json results;
    try {
        results = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        return failWith(jsonPath + " is not valid JSON: " + e.what(), nullptr);
    }
    if (!results.contains("tests") || !results["tests"].is_array() || results["tests"].empty())
        return failWith(jsonPath + " has no tests array", nullptr);
    double sum = 0;
    bool hidden = false;
    std::size_t checks = 0;  // the tests that are checks (JUnit has one test case each)
    for (const auto& t : results["tests"]) {
        for (const char* key : {"name", "score", "max_score", "status", "output", "visibility"})
            if (!t.contains(key)) return failWith(std::string(jsonPath) + ": a test without \"" + key + "\"", nullptr);
        sum += t["score"].get<double>();
        const std::string visibility = t["visibility"];
        // "hidden": the instructor's similarity test (similarity.hpp), worth nothing.
        const bool similarity = t.contains("tags") && t["tags"] == nlohmann::json::array({"similarity"});
        if (visibility != "visible" && visibility != "after_due_date" && !(visibility == "hidden" && similarity))
            return failWith("unexpected visibility " + visibility, nullptr);
        if (similarity && t["max_score"].get<double>() != 0)
            return failWith(jsonPath + ": the similarity test carries points", nullptr);
        if (!similarity) ++checks;
        if (visibility == "after_due_date") hidden = true;
    }
    if (!hidden) return failWith(jsonPath + ": no test is marked after_due_date (the hidden checks)", nullptr);
    if (results.contains("score"))
        return failWith(jsonPath + ": a top-level score would reveal the hidden checks", nullptr);
    if (expectTotal >= 0 && std::abs(sum - expectTotal) > 1e-9)
        return failWith(jsonPath + ": the tests' scores sum to " + std::to_string(sum) + ", expected " +
                            std::to_string(expectTotal),
                        nullptr);
    std::ifstream x(junitPath);
    if (!x) return failWith("no JUnit file " + junitPath, nullptr);
    std::stringstream text;
    text << x.rdbuf();
    const std::string xml = text.str();
    if (xml.rfind("<?xml", 0) != 0 || xml.find("<testsuites") == std::string::npos ||
        xml.find("</testsuites>") == std::string::npos)
        return failWith(junitPath + " is not a JUnit document", nullptr);
    std::size_t count = 0;
    for (std::size_t at = xml.find("<testcase "); at != std::string::npos; at = xml.find("<testcase ", at + 1)) ++count;
    if (count != checks)
        return failWith(
            junitPath + ": " + std::to_string(count) + " test cases, results.json has " + std::to_string(checks),
            nullptr);
    std::cout << "results.json and JUnit XML are well-formed; score " << sum << "\n";
    return 0;
}

/// What a Gradescope student reads of results.json: the top-level output and every visible test's.
std::string visibleText(const nlohmann::json& results) {
    std::string text = results.value("output", "") + "\n";
    for (const auto& t : results["tests"])
        if (t.value("visibility", "") == "visible") text += t.value("name", "") + "\n" + t.value("output", "") + "\n";
    return text;
}

/// --secret FILE: no line of FILE (trimmed, 20 characters or more) may appear in the visible text;
/// --expect-visible TEXT: each must appear there (so that the check above reads the right text).
int checkVisible(const std::string& jsonPath, const std::vector<std::string>& secrets,
                 const std::vector<std::string>& expected) {
    std::ifstream in(jsonPath);
    if (!in) return failWith("no results file " + jsonPath, nullptr);
    const std::string visible = visibleText(nlohmann::json::parse(in));
    for (const std::string& text : expected)
        if (visible.find(text) == std::string::npos)
            return failWith(jsonPath + ": the visible output does not say \"" + text + "\"", nullptr);
    for (const std::string& secret : secrets) {
        std::ifstream file(secret);
        if (!file) return failWith("cannot read " + secret, nullptr);
        int lines = 0;
        for (std::string line; std::getline(file, line);) {
            const auto first = line.find_first_not_of(" \t"), last = line.find_last_not_of(" \t\r");
            if (first == std::string::npos || last - first + 1 < 20) continue;
            ++lines;
            const std::string trimmed = line.substr(first, last - first + 1);
            if (visible.find(trimmed) != std::string::npos)
                return failWith(jsonPath + ": the visible output holds a line of " + secret + ": " + trimmed, nullptr);
        }
        std::cout << "none of the " << lines << " lines of " << secret << " is in the visible output\n";
    }
    return 0;
}

/// The doc comment of an exercise file: its last block of `///` lines (the one on the function;
/// a solution's helpers may carry their own).
std::string docComment(const std::string& path) {
    std::ifstream in(path);
    std::string line, block, last;
    while (std::getline(in, line)) {
        if (line.rfind("///", 0) == 0) {
            block += line + "\n";
        } else if (!block.empty()) {
            last = block;
            block.clear();
        }
    }
    return block.empty() ? last : block;
}

/// Stubs and solutions must state the same contract; a stub must throw, a solution must not.
int compareDocs(const Manifest& manifest, const std::string& stubs, const std::string& solutions) {
    for (const ExerciseInfo& e : manifest.exercises) {
        const std::string stub = stubs + "/" + e.file, solution = solutions + "/" + e.file;
        const std::string a = docComment(stub), b = docComment(solution);
        if (a.empty()) return failWith(stub + " has no doc comment", nullptr);
        if (a != b) return failWith(stub + " and " + solution + " have different doc comments", nullptr);
        std::ifstream s1(stub), s2(solution);
        std::stringstream t1, t2;
        t1 << s1.rdbuf();
        t2 << s2.rdbuf();
        // The call may be broken across lines (clang-format): blanks between "(" and the id do not count.
        std::string stubText = t1.str();
        std::erase_if(stubText, [](char c) { return c == ' ' || c == '\n' || c == '\t'; });
        if (stubText.find("throwNotImplemented(\"" + e.id + "\"") == std::string::npos)
            return failWith(stub + " does not throw NotImplemented(\"" + e.id + "\", ...)", nullptr);
        if (t2.str().find("NotImplemented") != std::string::npos)
            return failWith(solution + " still throws NotImplemented", nullptr);
    }
    std::cout << manifest.exercises.size() << " stubs and solutions share their doc comments\n";
    return 0;
}

/// The GitHub Classroom workflow gives each exercise its visible points (edge + random).
int checkClassroom(const Manifest& manifest, const std::string& path) {
    std::ifstream in(path);
    if (!in) return failWith("cannot read " + path, nullptr);
    std::string line, current;
    std::map<std::string, double> points;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        // A step's failure must show: `|| true` would hide a grader that did not build (exit 3).
        if (line.find("run:") != std::string::npos &&
            (line.find("|| true") != std::string::npos || line.find("|| :") != std::string::npos))
            return failWith(path + ": line " + std::to_string(lineNumber) + " hides a failed step: " + line, nullptr);
        const std::size_t only = line.find("--only ");
        if (only != std::string::npos) current = line.substr(only + 7, 4);
        const std::size_t score = line.find("max-score:");
        if (score != std::string::npos && !current.empty()) points[current] = std::atof(line.c_str() + score + 10);
    }
    for (const ExerciseInfo& e : manifest.exercises) {
        const double visible = e.points.edge + e.points.random;
        if (!points.count(e.id)) return failWith(path + " has no step for " + e.id, nullptr);
        if (points[e.id] != visible)
            return failWith(path + ": " + e.id + " max-score " + std::to_string(points[e.id]) +
                                ", the manifest's visible points are " + std::to_string(visible),
                            nullptr);
    }
    if (points.size() != manifest.exercises.size())
        return failWith(path + " has steps for exercises not in the manifest", nullptr);
    std::cout << path << " matches the manifest\n";
    return 0;
}

/// --expect-copy ID FILE: the similarity check flags a function of ID's file as identical (after
/// renaming) to one of FILE (repository-relative); --expect-no-copies ID: nothing of ID's file, not
/// even a near copy (the solutions' own files share helpers: ex10 holds ex05's half vector).
int checkCopies(const GraderConfig& cfg, const GradeReport& report, const std::string& id, const std::string& of,
                bool none) {
    const SimilarityReferences refs = loadSimilarityReferences(cfg.repoRoot);
    if (!refs.coreAvailable || !refs.solutionsAvailable)
        return failWith("the similarity check has no core/src or no solutions/ under " + cfg.repoRoot, &report);
    const std::vector<SimilarityFlag> flags = findSimilarities(refs, report);
    std::ostringstream text;
    printSimilarity(text, refs, flags);
    std::cout << text.str();
    const bool flagged =
        std::any_of(flags.begin(), flags.end(), [&](const SimilarityFlag& f) { return f.exercise == id; });
    if (none) return flagged ? failWith(id + ", written independently, was flagged", &report) : 0;
    if (std::none_of(flags.begin(), flags.end(),
                     [&](const SimilarityFlag& f) { return f.exercise == id && f.identical && f.referenceFile == of; }))
        return failWith(id + " was not flagged as a copy of " + of, &report);
    return 0;
}

/// --scan-handout DIR: no function body of a text file under DIR is, token for token as written, one
/// of core's formula sources, of core's second implementation in the unit tests or of a solution: the
/// export ships none of their code (docs/grading.md#the-handout-without-core-source). As written, not
/// after renaming: renaming makes short helpers (`{ return {v.x, v.y, v.z}; }`) all alike.
int scanHandout(const GraderConfig& cfg, const std::string& handout) {
    namespace fs = std::filesystem;
    const fs::path repo(cfg.repoRoot);
    std::vector<fs::path> sources = {
        repo / "core/include/lightlab/lighting_terms.hpp", repo / "core/include/lightlab/display.hpp",
        repo / "core/include/lightlab/lights/incident.hpp", repo / "tests/unit/independent_model.hpp"};
    // core/src's sources of the graded formulas: the explained path, the lights, the area lights'
    // photometry (the rest, scene files and the like, shares JSON helpers with the lab verbatim).
    for (const char* file : {"core/src/shade_explained.cpp", "core/src/shade_angles.cpp"})
        sources.push_back(repo / file);
    for (const char* folder : {"core/src/lights", "core/src/photometry", "solutions"})
        for (const auto& entry : fs::recursive_directory_iterator(repo / folder))
            if (entry.is_regular_file()) sources.push_back(entry.path());
    auto read = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    };
    // Twelve tokens: `{ return a; }` and the like are everywhere; E12's reflection has 16.
    constexpr std::size_t kMinTokens = 12;
    // Of the public headers only the formulas: their other functions (Attenuation::isNone, toLevel8)
    // are shipped on purpose.
    const std::set<std::string> headerFormulas = {"clampedDot",
                                                  "clampedCosine",
                                                  "cosinePower",
                                                  "reflectAboutNormal",
                                                  "halfVector",
                                                  "lambertFactor",
                                                  "phongSpecularFactor",
                                                  "blinnPhongSpecularFactor",
                                                  "insideSpotCone",
                                                  "spotFactor",
                                                  "attenuationFactor",
                                                  "applyDisplay",
                                                  "incidentTowardPosition"};
    std::map<std::vector<std::string>, std::string> references;
    for (const fs::path& p : sources) {
        const bool publicHeader = p.parent_path().string().find("core/include") != std::string::npos;
        for (const FunctionBody& b : functionBodies(read(p), fs::relative(p, repo).string()))
            if (b.text.size() >= kMinTokens && (!publicHeader || headerFormulas.count(b.name)))
                references.emplace(b.text, b.file + ":" + std::to_string(b.line) + " " + b.name);
    }
    std::size_t files = 0, found = 0;
    for (const auto& entry : fs::recursive_directory_iterator(handout)) {
        const std::string ext = entry.path().extension().string();
        if (!entry.is_regular_file() ||
            !(ext == ".cpp" || ext == ".hpp" || ext == ".h" || ext == ".md" || ext == ".inc"))
            continue;
        ++files;
        for (const FunctionBody& b : functionBodies(read(entry.path()), entry.path().string())) {
            const auto hit = references.find(b.text);
            if (hit == references.end()) continue;
            std::cerr << "the handout holds " << hit->second << ": " << b.file << ":" << b.line << " " << b.name
                      << "\n";
            ++found;
        }
    }
    if (found > 0)
        return failWith(std::to_string(found) + " function bodies of core's formulas or the solutions in " + handout,
                        nullptr);
    std::cout << files << " files of " << handout << " hold none of the " << references.size()
              << " function bodies of core's formula sources, core's unit-test model and the solutions\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    GradeOptions options;
    std::string config, expect, expectId, message, jsonPath, junitPath, docsStubs, docsSolutions, classroom;
    bool expectDiagnosis = false, expectNoDiagnosis = false;
    double expectTotal = -1;
    std::vector<std::string> secrets, expectVisible;
    std::string expectCopyId, expectCopyOf;  // --expect-copy exNN REFERENCE_FILE
    bool expectNoCopies = false;
    std::string scan;  // --scan-handout DIR
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&] {
            if (i + 1 >= args.size()) {
                std::cerr << a << " needs a value\n";
                std::exit(2);
            }
            return args[++i];
        };
        if (a == "--config")
            config = value();
        else if (a == "--cache")
            options.cacheDir = value();
        else if (a == "--replace")
            options.replacements.push_back(value());
        else if (a == "--time-limit")
            options.timeLimitSeconds = std::atof(value().c_str());
        else if (a == "--expect-total")
            expectTotal = std::atof(value().c_str());
        else if (a == "--expect-full" || a == "--expect-all-zero")
            expect = a;
        else if (a == "--expect-loses" || a == "--expect-zero") {
            expect = a;
            expectId = value();
        } else if (a == "--expect-message")
            message = lower(value());
        else if (a == "--expect-diagnosis")
            expectDiagnosis = true;
        else if (a == "--expect-no-diagnosis")
            expectNoDiagnosis = true;
        else if (a == "--check-json")
            jsonPath = value();
        else if (a == "--check-junit")
            junitPath = value();
        else if (a == "--check-classroom")
            classroom = value();
        else if (a == "--secret")
            secrets.push_back(value());
        else if (a == "--expect-visible")
            expectVisible.push_back(value());
        else if (a == "--expect-copy") {
            expectCopyId = value();
            expectCopyOf = value();
        } else if (a == "--scan-handout")
            scan = value();
        else if (a == "--expect-no-copies") {
            expectCopyId = value();
            expectNoCopies = true;
        } else if (a == "--compare-docs") {
            docsStubs = value();
            docsSolutions = value();
        } else if (!a.empty() && a[0] != '-')
            options.studentDir = a;
        else {
            std::cerr << "unknown option " << a << "\n";
            return 2;
        }
    }
    if (!jsonPath.empty()) {
        const int files = junitPath.empty() ? 0 : checkFiles(jsonPath, junitPath, expectTotal);
        return files != 0 ? files : checkVisible(jsonPath, secrets, expectVisible);
    }

    const GraderConfig cfg = loadConfig(config);
    const Manifest manifest = loadManifest(cfg.manifest);
    if (!docsStubs.empty()) return compareDocs(manifest, docsStubs, docsSolutions);
    if (!classroom.empty()) return checkClassroom(manifest, classroom);
    if (!scan.empty()) return scanHandout(cfg, scan);
    const GradeReport report = gradeSubmission(cfg, manifest, options);
    std::cout << "graded " << options.studentDir;
    for (const std::string& r : options.replacements) std::cout << " with " << r;
    std::cout << ": " << report.score() << " / " << report.maxScore() << " in " << report.seconds << " s\n";

    if (expectTotal >= 0 && std::abs(report.score() - expectTotal) > 1e-9)
        return failWith("total " + std::to_string(report.score()) + ", expected " + std::to_string(expectTotal),
                        &report);
    for (const ExerciseResult& e : report.exercises) {
        const bool target = e.info.id == expectId;
        if (expect == "--expect-full" && !full(e)) return failWith(e.info.id + " did not get all its points", &report);
        if (expect == "--expect-all-zero") {
            if (e.score() != 0) return failWith(e.info.id + " scored " + std::to_string(e.score()), &report);
            if (!message.empty() && lower(allText(e)).find(message) == std::string::npos)
                return failWith(e.info.id + "'s messages do not contain \"" + message + "\"", &report);
        }
        if ((expect == "--expect-loses" || expect == "--expect-zero") && !target && !full(e))
            return failWith(e.info.id + " lost points, but only " + expectId + " should", &report);
        if (target) {
            if (expect == "--expect-loses" && full(e))
                return failWith(expectId + " got all its points but should lose some", &report);
            if (expect == "--expect-zero" && e.score() != 0)
                return failWith(expectId + " scored " + std::to_string(e.score()) + ", expected 0", &report);
            if (!message.empty() && lower(allText(e)).find(message) == std::string::npos)
                return failWith(expectId + "'s messages do not contain \"" + message + "\":\n" + allText(e), &report);
            if (expectDiagnosis && !diagnosed(e, message))
                return failWith(expectId + ": no failing check's diagnosis (most likely) contains \"" + message +
                                    "\":\n" + allText(e),
                                &report);
            if (expectNoDiagnosis) {
                const std::string problem = undiagnosedProblem(e);
                if (!problem.empty()) return failWith(expectId + ": " + problem, &report);
            }
        }
    }
    if (!expectId.empty() && !manifest.find(expectId)) return failWith("no exercise " + expectId, &report);
    if (!expectCopyId.empty() || expectNoCopies) {
        const int copies = checkCopies(cfg, report, expectCopyId, expectCopyOf, expectNoCopies);
        if (copies != 0) return copies;
    }
    std::cout << "as expected\n";
    return 0;
}
