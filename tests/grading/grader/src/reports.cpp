#include "lightlab_grading/reports.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace lightlab::grading {

namespace {

std::string points(double v) {
    char buffer[32];
    if (std::abs(v - std::round(v)) < 1e-9) std::snprintf(buffer, sizeof buffer, "%d", int(std::round(v)));
    else std::snprintf(buffer, sizeof buffer, "%.2f", v);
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

/// Invalid UTF-8 (a student's program may print anything) becomes '?'.
std::string validUtf8(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        bool ok = length > 0 && i + length <= text.size();
        for (std::size_t k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
        if (ok) {
            out.append(text, i, length);
            i += length;
        } else {
            out += '?';
            ++i;
        }
    }
    return out;
}

std::string xmlEscape(const std::string& raw) {
    const std::string text = validUtf8(raw);
    std::string out;
    for (unsigned char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') out += ' ';  // not allowed in XML 1.0
                else out += char(c);
        }
    }
    return out;
}

}  // namespace

void printScoreTable(std::ostream& out, const GradeReport& report, const TableOptions& options) {
    out << "LightLab grading of " << report.studentDir << "  ("
        << (report.hiddenIncluded ? "visible and hidden checks"
                                  : report.hiddenAvailable ? "visible checks only" : "visible checks; the hidden ones are not in this copy")
        << ")\n\n";
    out << "  " << pad("exercise", 40) << pad("edge", 8) << pad("random", 8) << pad("hidden", 8) << pad("points", 10) << "\n";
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
                {"output", checkText(e, c)},
                {"visibility", c.visibleBeforeDueDate() ? "visible" : "after_due_date"},
                {"tags", nlohmann::json::array({e.info.id})},
            });
        }
    }
    nlohmann::json root = {
        {"output", "LightLab grading: visible checks " + points(visibleScore) + " / " + points(visibleMax) +
                       " points. The hidden checks (more edge cases and seeds) are shown after the due date. "
                       "Run tests/grade on your copy to see every failing input with a hint."},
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
        {"output", "The autograder itself failed (this is not about your code; please tell the course staff): " + message},
        {"visibility", "visible"},
        {"tests", nlohmann::json::array()},
    };
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string junitXml(const GradeReport& report) {
    int tests = 0, failures = 0, skipped = 0;
    std::ostringstream suites;
    for (const ExerciseResult& e : report.exercises) {
        int suiteFailures = 0, suiteSkipped = 0;
        double seconds = e.buildSeconds;
        std::ostringstream cases;
        for (const CheckResult& c : e.checks) {
            seconds += c.seconds;
            cases << "    <testcase classname=\"" << xmlEscape(e.info.id + "_" + e.info.function) << "\" name=\""
                  << xmlEscape(c.name + " (" + points(c.maxScore) + " points)") << "\" time=\"" << c.seconds << "\">\n";
            if (!c.ran) {
                ++suiteSkipped;
                cases << "      <skipped message=\"" << xmlEscape(c.summary) << "\"/>\n";
            } else if (!c.passed) {
                ++suiteFailures;
                cases << "      <failure message=\"" << xmlEscape(c.summary) << "\">" << xmlEscape(checkText(e, c)) << "</failure>\n";
            }
            cases << "    </testcase>\n";
        }
        tests += int(e.checks.size());
        failures += suiteFailures;
        skipped += suiteSkipped;
        suites << "  <testsuite name=\"" << xmlEscape(e.info.id + " " + e.info.title) << "\" tests=\"" << e.checks.size()
               << "\" failures=\"" << suiteFailures << "\" errors=\"0\" skipped=\"" << suiteSkipped << "\" time=\"" << seconds
               << "\">\n    <properties>\n      <property name=\"score\" value=\"" << points(e.score())
               << "\"/>\n      <property name=\"max_score\" value=\"" << points(e.maxScore()) << "\"/>\n    </properties>\n"
               << cases.str() << "  </testsuite>\n";
    }
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"LightLab grading\" tests=\"" << tests << "\" failures=\""
        << failures << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << report.seconds << "\">\n"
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
