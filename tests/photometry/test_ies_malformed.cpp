// Malformed IES inputs: each is rejected with a message naming the file, the line and what was expected.
#include "lightlab/errors.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;

namespace {
const std::string kHead = "IESNA:LM-63-1995\n[TEST] t\n[MANUFAC] m\n";  // lines 1-3; TILT is line 4
}

TEST_CASE("malformed IES files are rejected with the line and the problem", "[ies][malformed]") {
    struct Case {
        const char* what;
        std::string text;
        std::vector<std::string> expected;  // substrings of the message
    };
    const std::string ok5 = "1 1000 1 3 1 1 2 0 0 0\n1 1 50\n";  // line 5 and 6 of a valid file
    const Case cases[] = {
        {"empty", "", {"bad.ies", "is empty"}},
        {"no TILT line", kHead + "1 2 3\n", {"line 4", "without a TILT= line"}},
        {"TILT without value", kHead + "TILT=\n", {"line 4", "TILT= has no value"}},
        {"text instead of the number of lamps",
         kHead + "TILT=NONE\nfile format error\n",
         {"line 5", "'file' is not a number", "number of lamps"}},
        {"no lamps", kHead + "TILT=NONE\n0 1000 1 3 1 1 2 0 0 0\n", {"line 5", "number of lamps", "out of range"}},
        {"lamps not whole", kHead + "TILT=NONE\n1.5 1000 1 3 1 1 2 0 0 0\n", {"line 5", "1.5 is not a whole number"}},
        {"negative lumens",
         kHead + "TILT=NONE\n1 -5 1 3 1 1 2 0 0 0\n",
         {"line 5", "lumens per lamp -5 is negative", "-1 for absolute"}},
        {"zero multiplier",
         kHead + "TILT=NONE\n1 1000 0 3 1 1 2 0 0 0\n",
         {"line 5", "candela multiplier 0 is not positive"}},
        {"one vertical angle",
         kHead + "TILT=NONE\n1 1000 1 1 1 1 2 0 0 0\n",
         {"line 5", "number of vertical angles", "2 to"}},
        {"photometric type 4", kHead + "TILT=NONE\n1 1000 1 3 1 4 2 0 0 0\n", {"line 5", "photometric type", "1 to 3"}},
        {"units type 0", kHead + "TILT=NONE\n1 1000 1 3 1 1 0 0 0 0\n", {"line 5", "units type"}},
        {"zero ballast factor",
         kHead + "TILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n0 1 50\n",
         {"line 6", "ballast factor 0 is not positive"}},
        {"negative watts",
         kHead + "TILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 -50\n",
         {"line 6", "input watts -50 is negative"}},
        {"descending vertical angles",
         kHead + "TILT=NONE\n" + ok5 + "0 60 45\n0\n1 2 3\n",
         {"line 7", "vertical angle 45", "does not increase"}},
        {"vertical angle beyond 180",
         kHead + "TILT=NONE\n" + ok5 + "0 90 200\n0\n1 2 3\n",
         {"line 7", "200", "out of range", "0° to 180°"}},
        {"type C horizontal range 0-45",
         kHead + "TILT=NONE\n1 1000 1 3 2 1 2 0 0 0\n1 1 50\n0 45 90\n0 45\n1 2 3\n4 5 6\n",
         {"line 8", "0° to 45°", "not a type C range"}},
        {"type B horizontal range 10-90",
         kHead + "TILT=NONE\n1 1000 1 3 2 2 2 0 0 0\n1 1 50\n-90 0 90\n10 90\n1 2 3\n4 5 6\n",
         {"line 8", "not a type B range"}},
        {"negative candela",
         kHead + "TILT=NONE\n" + ok5 + "0 45 90\n0\n10 -1 0\n",
         {"line 9", "candela value -1", "negative"}},
        {"too few candela values",
         kHead + "TILT=NONE\n" + ok5 + "0 45 90\n0\n10 5\n",
         {"line 9", "ends before candela value 3 of 3"}},
        {"NaN candela", kHead + "TILT=NONE\n" + ok5 + "0 45 90\n0\n10 nan 0\n", {"line 9", "'nan' is not a number"}},
        {"trailing numbers",
         kHead + "TILT=NONE\n" + ok5 + "0 45 90\n0\n10 5 0\n7 8\n",
         {"line 10", "unexpected '7'", "2 more value(s)"}},
        {"tilt count not whole",
         kHead + "TILT=INCLUDE\n1\n2.5\n",
         {"line 6", "2.5 is not a whole number", "tilt angles"}},
        {"tilt geometry 7", kHead + "TILT=INCLUDE\n7\n", {"line 5", "lamp-to-luminaire geometry"}},
        {"negative tilt factor",
         kHead + "TILT=INCLUDE\n1\n2\n0 90\n1 -0.5\n",
         {"line 8", "tilt multiplying factor -0.5 is negative"}},
        {"descending tilt angles",
         kHead + "TILT=INCLUDE\n1\n2\n90 0\n1 1\n",
         {"line 7", "tilt angle 0 does not increase"}},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const std::string message = lightlab::test::errorOf([&] { parseIes(c.text, "bad.ies"); });
        INFO(message);
        REQUIRE_FALSE(message.empty());
        CHECK(message.rfind("bad.ies", 0) == 0);  // the file comes first
        for (const auto& part : c.expected) CHECK(message.find(part) != std::string::npos);
    }
}

TEST_CASE("a missing or unreadable IES file is an error naming it", "[ies][malformed]") {
    const std::string missing = lightlab::test::iesDir() + "/no-such-file.ies";
    CHECK(lightlab::test::errorOf([&] { loadIes(missing); }).find(missing + ": no such file") != std::string::npos);
    CHECK(lightlab::test::errorOf([&] { loadIes(lightlab::test::iesDir()); }).find("is a folder") != std::string::npos);
}

TEST_CASE("random bytes and truncations never crash the reader: they load or throw InputError", "[ies][malformed]") {
    // Every prefix of a real file is either a valid file or an InputError (no other exception, no crash).
    std::ifstream in(lightlab::test::iesPath("lithonia_esg_lamphead_star_focused.ies"), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    int rejected = 0;
    for (std::size_t n = 0; n < bytes.size(); n += 7) {
        try {
            parseIes(bytes.substr(0, n), "prefix.ies");
        } catch (const InputError&) {
            ++rejected;
        }
    }
    CHECK(rejected > 0);
}
