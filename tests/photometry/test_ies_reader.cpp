// The IES reader on synthetic files: every edition's first line, the tolerated layouts (commas,
// CRLF, Latin-1, END, Ctrl-Z, no final newline), TILT=INCLUDE and TILT=<file>, multipliers.
#include "lightlab/errors.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;

namespace {

/// A small valid type C file: 3 vertical x 2 horizontal angles (0–90 would be quadrant; 0–180 here).
std::string body(const std::string& tilt = "TILT=NONE") {
    return tilt +
           "\n"
           "1 1000 1 3 2 1 2 0.5 0.5 0\n"
           "1 1 50\n"
           "0 45 90\n"
           "0 180\n"
           "100 50 0\n"
           "120 60 10\n";
}

}  // namespace

TEST_CASE("every edition's first line is recognised", "[ies][reader]") {
    struct Case {
        std::string first;
        IesEdition edition;
    };
    const Case cases[] = {
        {"IESNA:LM-63-1995", IesEdition::LM63_1995}, {"IESNA:LM-63-2002", IesEdition::LM63_2002},
        {"IES:LM-63-2019", IesEdition::LM63_2019},   {"IESNA91", IesEdition::LM63_1991},
        {"iesna:lm-63-2002", IesEdition::LM63_2002},  // case does not matter
    };
    for (const Case& c : cases) {
        INFO(c.first);
        const IesFile f = parseIes(c.first + "\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\n" + body(), "x.ies");
        CHECK(f.edition == c.edition);
        CHECK(f.versionLine == c.first);
        CHECK(f.keywords.size() == 4);
        CHECK(f.candela.size() == 6);
    }
    // No version line: 1986, and the first line is header text.
    const IesFile old = parseIes("Some Lighting Co.\nModel 12\n" + body(), "old.ies");
    CHECK(old.edition == IesEdition::LM63_1986);
    CHECK(old.freeText == std::vector<std::string>{"Some Lighting Co.", "Model 12"});
    // A file that is nothing but its TILT line and numbers (allowed by 1986) reads too.
    CHECK(parseIes(body(), "bare.ies").candela.size() == 6);
}

TEST_CASE("commas, spaces, line breaks, CRLF, END, Ctrl-Z and a missing final newline read the same", "[ies][reader]") {
    const std::string head = "IESNA:LM-63-2002\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\n";
    const IesFile reference = parseIes(head + body(), "a.ies");
    auto crlf = [](std::string s) {
        std::string out;
        for (char c : s) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
        return out;
    };
    const std::string variants[] = {
        crlf(head + body()),
        head + "TILT=NONE\n1,1000,1,3,2,1,2,0.5,0.5,0\n1,1,50\n0,45,90\n0,180\n100,50,0\n120,60,10\n",
        head + "TILT=NONE\n1\n1000\n1\n3\n2\n1\n2\n.5\n.5\n.0\n1.\n1.\n50.\n0\n45\n90\n0\n180\n100\n50\n0\n120\n60\n10",
        head + "TILT=NONE\n 1 1000 1 3 2 1 2 0.5 0.5 0 1 1 50 0 45 90 0 180 100 50 0 120 60 10   \n",
        head + body() + "END\n",
        head + body() + "END\r\n\x1A",
        head + body() + "\x1A garbage after the DOS end-of-file mark",
        crlf(head + body()) + "end",
        head + "TILT=NONE\n1, 1000 ,1\t3 2 1 2 +0.5 0.5 0\n1 1 50\n0 45 90\n0 180\n100 50 0\n120 60 10\n",
    };
    for (const std::string& v : variants) {
        INFO(v);
        const IesFile f = parseIes(v, "b.ies");
        CHECK(f.verticalDeg == reference.verticalDeg);
        CHECK(f.horizontalDeg == reference.horizontalDeg);
        CHECK(f.candela == reference.candela);
        CHECK(f.lumensPerLamp == reference.lumensPerLamp);
        CHECK(f.width == reference.width);
        CHECK(f.inputWatts == reference.inputWatts);
    }
}

TEST_CASE("Latin-1 header bytes become UTF-8, valid UTF-8 stays as it is", "[ies][reader]") {
    const IesFile latin = parseIes("IESNA:LM-63-1995\n[TEST] 30\xB0 beam, \xC4hnlich\n[MANUFAC] m\n" + body(), "l.ies");
    CHECK(*latin.keyword("TEST") == "30\xC2\xB0 beam, \xC3\x84hnlich");
    const IesFile utf8 = parseIes("IESNA:LM-63-1995\n[TEST] 30\xC2\xB0 beam\n[MANUFAC] m\n" + body(), "u.ies");
    CHECK(*utf8.keyword("TEST") == "30\xC2\xB0 beam");
}

TEST_CASE("TILT=INCLUDE: geometry, angles and factors are read and scale the table at the given tilt",
          "[ies][reader][tilt]") {
    const std::string tilt = "TILT=INCLUDE\n1\n4\n0 30 60 90\n1.0 0.9 0.7 0.5";
    const IesFile f = parseIes("IESNA:LM-63-1995\n[TEST] t\n[MANUFAC] m\n" + body(tilt), "t.ies");
    CHECK(f.tilt.kind == IesTilt::Kind::Include);
    CHECK(f.tilt.lampToLuminaireGeometry == 1);
    CHECK(f.tilt.anglesDeg == std::vector<double>{0, 30, 60, 90});
    CHECK(f.tilt.factors == std::vector<double>{1.0, 0.9, 0.7, 0.5});
    CHECK(f.tilt.factorAt(0) == 1.0);
    CHECK(f.tilt.factorAt(45) == Approx(0.8));  // halfway between 0.9 and 0.7
    CHECK(f.tilt.factorAt(120) == 0.5);         // constant beyond the last angle
    CHECK(f.candela.size() == 6);               // the numbers after the tilt block are the usual ones
    // The table at tilt 45°: every candela value × 0.8 (C0, 0°: 100 cd).
    const GoniometricTable t = goniometricTableFromIes(f, 45);
    CHECK(t.sample(0, 0) == Approx(80.0));
    CHECK(goniometricTableFromIes(f, 0).sample(0, 0) == Approx(100.0));
}

TEST_CASE("TILT=<file> reads the tilt data from a file next to the IES file", "[ies][reader][tilt]") {
    const lightlab::test::ScratchDir dir("tilt-file");
    lightlab::test::writeFile(dir / "lamp.tlt", "2\r\n2\r\n0 90\r\n1 0.6\r\n");
    const std::string ies = "IESNA:LM-63-1995\n[TEST] t\n[MANUFAC] m\n" + body("TILT=lamp.tlt");
    lightlab::test::writeFile(dir / "lum.ies", ies);
    const IesFile f = loadIes((dir / "lum.ies").string());
    CHECK(f.tilt.kind == IesTilt::Kind::File);
    CHECK(f.tilt.lampToLuminaireGeometry == 2);
    CHECK(f.tilt.factorAt(90) == 0.6);
    // A missing tilt file is an error naming it.
    const std::string message =
        lightlab::test::errorOf([&] { parseIes(ies, (dir / "elsewhere" / "lum.ies").string()); });
    CHECK(message.find("lamp.tlt") != std::string::npos);
    CHECK(message.find("no such file") != std::string::npos);
}

TEST_CASE("multipliers: candela multiplier, ballast factor, and the third factor only before 2002", "[ies][reader]") {
    const std::string numbers = "TILT=NONE\n1 -1 2.0 2 1 1 2 0 0 0\n0.5 0.8 10\n0 90\n0\n100 100\n";
    const IesFile y1995 = parseIes("IESNA:LM-63-1995\n[TEST] t\n[MANUFAC] m\n" + numbers, "a.ies");
    CHECK(y1995.candelaScale() == Approx(2.0 * 0.5 * 0.8));  // ballast-lamp photometric factor applies
    const IesFile y2002 =
        parseIes("IESNA:LM-63-2002\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\n" + numbers, "b.ies");
    CHECK(y2002.candelaScale() == Approx(2.0 * 0.5));  // "future use": not a factor
    const IesFile y2019 =
        parseIes("IES:LM-63-2019\n[TEST] t\n[TESTLAB] l\n[ISSUEDATE] d\n[MANUFAC] m\n" + numbers, "c.ies");
    CHECK(y2019.thirdFactor == 0.8);                   // the file generation type is kept...
    CHECK(y2019.candelaScale() == Approx(2.0 * 0.5));  // ...but does not scale the candela
    CHECK(goniometricTableFromIes(y1995).sample(45, 0) == Approx(100 * 0.8));
    CHECK(y1995.absolutePhotometry());
}

TEST_CASE("missing required keywords and non-standard ones are warnings, not errors", "[ies][reader]") {
    const IesFile f = parseIes("IESNA:LM-63-2002\n[TEST] t\n[FIXTURE] x\n[_MINE] y\n" + body(), "k.ies");
    REQUIRE(f.warnings.size() == 2);
    CHECK(f.warnings[0].find("[FIXTURE]") != std::string::npos);  // [_MINE] is a user keyword: allowed
    CHECK(f.warnings[0].find("_MINE") == std::string::npos);
    CHECK(f.warnings[1].find("[TESTLAB], [ISSUEDATE], [MANUFAC]") != std::string::npos);
}

TEST_CASE("the luminous opening is described in metres from either unit", "[ies][reader]") {
    IesFile f;
    f.unitsType = 1;  // feet
    f.width = 2;
    f.length = 4;
    CHECK(f.luminousOpening() == "a 0.61 m x 1.22 m rectangle");
    f.unitsType = 2;
    f.width = f.length = -0.3;
    CHECK(f.luminousOpening() == "a circle of 0.3 m diameter");
    f.width = f.length = f.height = 0;
    CHECK(f.luminousOpening().find("point") != std::string::npos);
}
