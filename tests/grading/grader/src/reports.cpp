#include "lightlab_grading/reports.hpp"

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lightlab_grading/xml_text.hpp"

namespace lightlab::grading {

namespace {

std::string points(double v) {
    char buffer[32];
    if (std::abs(v - std::round(v)) < 1e-9)
        std::snprintf(buffer, sizeof buffer, "%d", int(std::round(v)));
    else
        std::snprintf(buffer, sizeof buffer, "%.2f", v);
    return buffer;
}

std::string pad(std::string s, std::size_t width) {
    // Width in characters, not bytes (titles hold no multi-byte letters, but be safe).
    std::size_t chars = 0;
    for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
    if (chars < width) s.append(width - chars, ' ');
    return s;
}

const CheckResult* find(const ExerciseResult& e, CheckKind kind) {
    for (const CheckResult& c : e.checks)
        if (c.kind == kind) return &c;
    return nullptr;
}

std::string cell(const CheckResult* c) {
    if (!c || !c->ran) return "-";
    return points(c->score) + "/" + points(c->maxScore);
}

/// What the student reads for one check (results.json's "output", JUnit's failure text).
std::string checkText(const ExerciseResult& e, const CheckResult& c) {
    std::string s = e.info.id + " " + e.info.title + ", " + c.name + ": " + c.summary + "\n";
    if (!e.problem.empty() && !e.problemDetails.empty()) s += "\n" + e.problemDetails + "\n";
    if (!c.details.empty()) s += "\n" + c.details;
    if (!e.compilerWarnings.empty()) s += "\nThe compiler said:\n" + e.compilerWarnings;
    s += "\nFile: " + e.info.file + " (function " + e.info.function + ")\n";
    return s;
}

std::string xmlEscape(const std::string& raw) { return xmlText(raw); }

/// What a failed check's <failure type="..."> says: why no check could run, or how the check failed.
std::string failureType(const ExerciseResult& e, const CheckResult& c) {
    if (!e.problem.empty()) return e.problem;
    return c.wrong > 0 ? "wrong values" : "did not finish";
}

/// Ant's timestamp: local time without a zone, "2026-01-31T12:00:00".
std::string timestampNow() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &local);
    return buffer;
}

std::string hostName() {
    char buffer[256] = {};
    if (gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "localhost";
    return buffer;
}

}  // namespace

void printScoreTable(std::ostream& out, const GradeReport& report, const TableOptions& options) {
    out << "LightLab grading of " << report.studentDir << "  ("
        << (report.hiddenIncluded    ? "visible and hidden checks"
            : report.hiddenAvailable ? "visible checks only"
                                     : "visible checks; the hidden ones are not in this copy")
        << ")\n\n";
    if (!report.submissionNote.empty())
        out << report.submissionNote << (report.submissionNote.back() == '\n' ? "\n" : "\n\n");
    out << "  " << pad("exercise", 40) << pad("edge", 8) << pad("random", 8) << pad("hidden", 8) << pad("points", 10)
        << "\n";
    for (const ExerciseResult& e : report.exercises) {
        std::string note = e.problem;
        if (note.empty()) {
            for (const CheckResult& c : e.checks)
                if (c.ran && !c.passed) {
                    note = c.name + ": " + c.summary;
                    break;
                }
        }
        if (note.size() > 90) note = note.substr(0, 87) + "...";
        out << "  " << pad(e.info.id + " " + e.info.title, 40) << pad(cell(find(e, CheckKind::EdgeCases)), 8)
            << pad(cell(find(e, CheckKind::RandomInputs)), 8) << pad(cell(find(e, CheckKind::Hidden)), 8)
            << pad(points(e.score()) + " / " + points(e.maxScore()), 10) << note << "\n";
    }
    out << "  " << pad("total", 64) << points(report.score()) << " / " << points(report.maxScore()) << "\n";
    if (report.maxScore() < report.possibleScore())
        out << "  (" << points(report.possibleScore() - report.maxScore()) << " more points are in the hidden checks, "
            << "which the course's autograder runs)\n";

    if (!options.details) return;
    for (const ExerciseResult& e : report.exercises) {
        bool failed = false;
        for (const CheckResult& c : e.checks) failed = failed || (c.ran && !c.passed);
        if (!failed || e.problem == "not implemented yet") {
            if (options.warnings && !e.compilerWarnings.empty())
                out << "\n" << e.info.id << " " << e.info.file << ": the compiler said:\n" << e.compilerWarnings;
            continue;
        }
        out << "\n" << e.info.id << " " << e.info.title << " (" << e.source << ")\n";
        if (!e.problem.empty()) {
            out << "  " << e.problem << "\n";
            if (!e.problemDetails.empty()) {
                std::istringstream lines(e.problemDetails);
                for (std::string line; std::getline(lines, line);) out << "    " << line << "\n";
            }
            continue;
        }
        for (const CheckResult& c : e.checks) {
            if (!c.ran || c.passed) continue;
            out << "  " << c.name << ": " << c.summary << "\n";
            std::istringstream lines(c.details);
            for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
        }
    }
    if (report.score() < report.maxScore())
        out << "\nThe lab shows where your values depart from core's: build it, then run "
               "`lightlab render SCENE -o out.png --impl student` or open the lab in student mode.\n";
}

std::string gradescopeJson(const GradeReport& report) {
    nlohmann::json tests = nlohmann::json::array();
    double visibleScore = 0, visibleMax = 0;
    int exerciseNumber = 0;
    for (const ExerciseResult& e : report.exercises) {
        ++exerciseNumber;
        int checkNumber = 0;
        for (const CheckResult& c : e.checks) {
            ++checkNumber;
            if (!c.ran) continue;
            if (c.visibleBeforeDueDate()) {
                visibleScore += c.score;
                visibleMax += c.maxScore;
            }
            tests.push_back({
                {"name", e.info.id + " " + e.info.title + ": " + c.name},
                {"number", std::to_string(exerciseNumber) + "." + std::to_string(checkNumber)},
                {"score", c.score},
                {"max_score", c.maxScore},
                {"status", c.passed ? "passed" : "failed"},
                {"output", validUtf8(checkText(e, c))},
                {"visibility", c.visibleBeforeDueDate() ? "visible" : "after_due_date"},
                {"tags", nlohmann::json::array({e.info.id})},
            });
        }
    }
    nlohmann::json root = {
        {"output", validUtf8((report.submissionNote.empty() ? "" : report.submissionNote + "\n") +
                             "LightLab grading: visible checks " + points(visibleScore) + " / " + points(visibleMax) +
                             " points. The hidden checks (more edge cases and seeds) are shown after the due date. "
                             "Run tests/grade on your copy to see every failing input with a hint.")},
        {"visibility", "visible"},
        {"stdout_visibility", "hidden"},
        {"execution_time", report.seconds},
        {"tests", tests},
        {"extra_data", {{"grader", "LightLab tests/grade"}, {"hidden_checks_run", report.hiddenIncluded}}},
    };
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string gradescopeErrorJson(const std::string& message) {
    nlohmann::json root = {
        {"score", 0},
        {"output",
         "The autograder itself failed (this is not about your code; please tell the course staff): " + message},
        {"visibility", "visible"},
        {"tests", nlohmann::json::array()},
    };
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string junitXml(const GradeReport& report) {
    // The layout of Apache Ant's JUnit reports, valid against tests/grading/junit/ant-junit.xsd
    // (every attribute Ant writes; time as a plain decimal; a failure's type).
    int tests = 0, failures = 0, skipped = 0, id = 0;
    const std::string timestamp = timestampNow(), host = xmlEscape(hostName());
    std::ostringstream suites;
    for (const ExerciseResult& e : report.exercises) {
        int suiteFailures = 0, suiteSkipped = 0;
        double seconds = e.buildSeconds;
        std::ostringstream cases;
        for (const CheckResult& c : e.checks) {
            seconds += c.seconds;
            cases << "    <testcase classname=\"" << xmlEscape(e.info.id + "_" + e.info.function) << "\" name=\""
                  << xmlEscape(c.name + " (" + points(c.maxScore) + " points)") << "\" time=\""
                  << decimalSeconds(c.seconds) << "\">\n";
            if (!c.ran) {
                ++suiteSkipped;
                cases << "      <skipped message=\"" << xmlEscape(c.summary) << "\"/>\n";
            } else if (!c.passed) {
                ++suiteFailures;
                cases << "      <failure message=\"" << xmlEscape(c.summary) << "\" type=\""
                      << xmlEscape(failureType(e, c)) << "\">" << xmlEscape(checkText(e, c)) << "</failure>\n";
            }
            cases << "    </testcase>\n";
        }
        tests += int(e.checks.size());
        failures += suiteFailures;
        skipped += suiteSkipped;
        suites << "  <testsuite name=\"" << xmlEscape(e.info.id + " " + e.info.title) << "\" package=\"lightlab\" id=\""
               << id++ << "\" timestamp=\"" << timestamp << "\" hostname=\"" << host << "\" tests=\"" << e.checks.size()
               << "\" failures=\"" << suiteFailures << "\" errors=\"0\" skipped=\"" << suiteSkipped << "\" time=\""
               << decimalSeconds(seconds) << "\">\n    <properties>\n      <property name=\"score\" value=\""
               << points(e.score()) << "\"/>\n      <property name=\"max_score\" value=\"" << points(e.maxScore())
               << "\"/>\n    </properties>\n"
               << cases.str() << "    <system-out/>\n    <system-err/>\n  </testsuite>\n";
    }
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"LightLab grading\" tests=\"" << tests
        << "\" failures=\"" << failures << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\""
        << decimalSeconds(report.seconds) << "\">\n"
        << suites.str() << "</testsuites>\n";
    return out.str();
}

void writeTextFile(const std::string& path, const std::string& text) {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace lightlab::grading
