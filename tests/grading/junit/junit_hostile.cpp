// Hostile output against the reports (docs/grading.md, "The reports"): byte sequences that are not
// UTF-8 or not allowed in XML must leave the JUnit file well-formed and valid against ant-junit.xsd,
// and results.json valid JSON. Checks the UTF-8 validator byte for byte against Unicode's table of
// well-formed sequences, then writes both reports of a run whose checks printed such bytes.
//
// usage: lightlab_junit_hostile OUT.xml OUT.json     (the ctest then runs xmllint --schema on OUT.xml)
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lightlab_grading/reports.hpp"
#include "lightlab_grading/xml_text.hpp"

namespace {

using namespace lightlab::grading;

int failures = 0;

std::string hex(const std::string& s) {
    std::string out;
    char b[4];
    for (unsigned char c : s) {
        std::snprintf(b, sizeof b, "%02X ", c);
        out += b;
    }
    return out;
}

void expectEqual(const std::string& what, const std::string& got, const std::string& want) {
    if (got == want) return;
    ++failures;
    std::cerr << "FAIL: " << what << ": got [" << hex(got) << "], expected [" << hex(want) << "]\n";
}

const std::string R = "\xEF\xBF\xBD";  // U+FFFD

/// The hostile text a submission may print: every kind of ill-formed or XML-illegal sequence.
const std::string kHostile =
    std::string("surrogate \xED\xA0\x80 low \xED\xBF\xBF, U+FFFF \xEF\xBF\xBF, U+FFFE \xEF\xBF\xBE, ") +
    "overlong \xC0\xAF \xE0\x80\xAF \xF0\x80\x80\xAF, F5 \xF5\x80\x80\x80, FF \xFF, " +
    "above U+10FFFF \xF4\x90\x80\x80, stray \x80, cut \xE2\x82, NUL " + std::string(1, '\0') +
    " BEL \x07 ESC \x1B[31m, DEL \x7F, markup </failure>]]><!-- & \"' " +
    "and fine: \xC3\xA9 \xE2\x82\xAC \xF0\x9D\x84\x9E \xEF\xBF\xBD\n";

void utf8Table() {
    // Well-formed text stays byte for byte (the edges of each row of Unicode's table).
    for (const std::string& ok :
         {std::string("plain"), std::string("\xC2\x80"), std::string("\xDF\xBF"), std::string("\xE0\xA0\x80"),
          std::string("\xED\x9F\xBF"), std::string("\xEE\x80\x80"), std::string("\xEF\xBF\xBF"),
          std::string("\xF0\x90\x80\x80"), std::string("\xF4\x8F\xBF\xBF")})
        expectEqual("validUtf8 keeps " + hex(ok), validUtf8(ok), ok);
    // Ill-formed: one U+FFFD per maximal ill-formed subpart.
    expectEqual("surrogate ED A0 80", validUtf8("a\xED\xA0\x80z"), "a" + R + R + R + "z");
    expectEqual("surrogate ED BF BF", validUtf8("\xED\xBF\xBF"), R + R + R);
    expectEqual("overlong C0 AF", validUtf8("\xC0\xAF"), R + R);
    expectEqual("overlong C1 BF", validUtf8("\xC1\xBF"), R + R);
    expectEqual("overlong E0 80 AF", validUtf8("\xE0\x80\xAF"), R + R + R);
    expectEqual("overlong F0 8F BF BF", validUtf8("\xF0\x8F\xBF\xBF"), R + R + R + R);
    expectEqual("above U+10FFFF F4 90 80 80", validUtf8("\xF4\x90\x80\x80"), R + R + R + R);
    expectEqual("lead F5", validUtf8("\xF5\x80\x80\x80"), R + R + R + R);
    expectEqual("lead FF", validUtf8("\xFF"), R);
    expectEqual("stray continuation", validUtf8("\x80\xBF"), R + R);
    expectEqual("truncated E2 82", validUtf8("\xE2\x82"), R);
    expectEqual("truncated E2 82 then ASCII", validUtf8("\xE2\x82z"), R + "z");
    expectEqual("truncated F0 9D 84", validUtf8("\xF0\x9D\x84!"), R + "!");
    // XML: U+FFFE, U+FFFF and control characters other than tab, LF, CR are not characters of XML 1.0.
    expectEqual("xml U+FFFF", xmlText("\xEF\xBF\xBF"), R);
    expectEqual("xml U+FFFE", xmlText("\xEF\xBF\xBE"), R);
    expectEqual("xml NUL BEL ESC", xmlText(std::string("\0\x07\x1B", 3)), R + R + R);
    expectEqual("xml tab LF CR", xmlText("\t\n\r"), "\t\n\r");
    expectEqual("xml DEL and U+0085 are allowed", xmlText("\x7F\xC2\x85"), "\x7F\xC2\x85");
    expectEqual("xml markup", xmlText("<a href=\"x\">&'</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&apos;&lt;/a&gt;");
    expectEqual("xml keeps U+10FFFF", xmlText("\xF4\x8F\xBF\xBF"), "\xF4\x8F\xBF\xBF");
    // Seconds as xs:decimal.
    expectEqual("time 2.5197e-05", decimalSeconds(2.5197e-05), "0.000025");
    expectEqual("time 12.5", decimalSeconds(12.5), "12.500000");
    expectEqual("time 1e20 keeps no exponent", decimalSeconds(1e20), "100000000000000000000.000000");
    expectEqual("time NaN", decimalSeconds(0.0 / 0.0), "0.000000");
}

GradeReport hostileReport() {
    GradeReport report;
    report.studentDir = "submission \xED\xA0\x80";
    report.seconds = 2.5197e-05;
    ExerciseInfo info{"ex01", "ex01_lambert.cpp", "lambert", "Lambert \xEF\xBF\xBF", {1, 1, 1}};
    ExerciseResult wrong;
    wrong.info = info;
    wrong.source = "ex01_lambert.cpp";
    wrong.buildSeconds = 1.25e-07;
    CheckResult edge{CheckKind::EdgeCases,
                     "edge cases",
                     0,
                     1,
                     false,
                     true,
                     "1 of 9 cases wrong: " + kHostile,
                     kHostile,
                     9,
                     1,
                     3.1e-06,
                     kHostile};
    CheckResult random{CheckKind::RandomInputs, "random inputs", 1, 1, true, true, "all right", "", 100, 0, 1e-3, ""};
    CheckResult hidden{
        CheckKind::Hidden, "hidden checks", 0, 1, false, false, "not in this copy " + kHostile, "", 0, 0, 0, ""};
    wrong.checks = {edge, random, hidden};
    wrong.compilerWarnings = kHostile;
    ExerciseResult crashed;
    crashed.info = {"ex02", "ex02_ambient_diffuse.cpp", "ambientDiffuse", "Ambient and diffuse", {1, 1, 0}};
    crashed.problem = "does not compile \x1B[1m\xED\xA0\x80";
    crashed.problemDetails = kHostile;
    crashed.checks = {CheckResult{CheckKind::EdgeCases, "edge cases", 0, 1, false, true, "crashed (SIGSEGV)", kHostile,
                                  1, 0, 5e-9, ""}};
    report.exercises = {wrong, crashed};
    return report;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: lightlab_junit_hostile OUT.xml OUT.json\n";
        return 2;
    }
    utf8Table();
    const GradeReport report = hostileReport();
    writeTextFile(argv[1], junitXml(report));
    const std::string json = gradescopeJson(report);
    writeTextFile(argv[2], json);
    try {
        const auto parsed = nlohmann::json::parse(json);  // strict: throws on ill-formed UTF-8
        if (parsed["tests"].size() != 3) {
            ++failures;
            std::cerr << "FAIL: results.json has " << parsed["tests"].size() << " tests, expected 3\n";
        }
    } catch (const std::exception& e) {
        ++failures;
        std::cerr << "FAIL: results.json is not valid JSON: " << e.what() << "\n";
    }
    if (validUtf8(json) != json) {
        ++failures;
        std::cerr << "FAIL: results.json holds ill-formed UTF-8\n";
    }
    std::cout << (failures ? "FAILED" : "the validator, the JUnit writer and results.json held") << "\n";
    return failures ? 1 : 0;
}
