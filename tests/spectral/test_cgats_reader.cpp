// The CGATS reader on colord-data's real files (what `head -40` of each shows).
#include "lightlab/spectral/cgats_file.hpp"
#include "lightlab/spectral/spectral_table.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

TEST_CASE("colord's CIE 1931 file: identifier CMF and 95 fields SPEC_360 ... SPEC_830 and three sets x̄ ȳ z̄",
          "[cgats]") {
    const CgatsFile f = loadCgats(test::colord().dir().string() + "/cmf/CIE1931-2deg-XYZ.cmf");
    CHECK(f.identifier == "CMF");
    REQUIRE(f.fields.size() == 95);
    CHECK(f.fields.front() == "SPEC_360");
    CHECK(f.fields.back() == "SPEC_830");
    REQUIRE(f.sets.size() == 3);
    REQUIRE(f.keyword("DISPLAY") != nullptr);
    CHECK(f.keyword("DISPLAY")->value == "CIE1931-2deg-XYZ");  // the quotes are not part of the value
    const auto sets = spectraFromCgats(f, SpectrumUse::ColourMatching);
    // CIE 15:2004, the table of the 1931 observer: ȳ(555) = 1.0000, x̄(600) = 1.0622, z̄(450) = 1.7721 ...
    CHECK(sets[1].spectrum.at(555) == Approx(1.0).margin(1e-12));
    CHECK(sets[0].spectrum.at(600) == Approx(1.0622).margin(1e-12));
    CHECK(sets[2].spectrum.at(450) == Approx(1.77211).margin(1e-12));
    CHECK(sets[0].spectrum.firstNm() == 360);
    CHECK(sets[0].spectrum.lastNm() == 830);
}

TEST_CASE("colord's CIE-A file names its 1 nm fields in thousandths of a nm (SPEC_300000) and reads as 300-830 nm",
          "[cgats]") {
    const CgatsFile f = loadCgats(test::colord().dir().string() + "/illuminant/CIE-A.sp");
    CHECK(f.identifier == "SPECT");
    CHECK(f.fields.front() == "SPEC_300000");
    const auto sets = spectraFromCgats(f, SpectrumUse::Emission);
    REQUIRE(sets.size() == 1);
    const Spectrum& a = sets[0].spectrum;
    CHECK(a.size() == 531);
    CHECK(a.firstNm() == 300);
    CHECK(a.lastNm() == 830);
    CHECK(a.at(560) == Approx(1.0).margin(1e-12));  // CIE A is 100 at 560 nm; colord scales it to 1
}

TEST_CASE("colord's test-colour samples: SAMPLE_ID then 95 reflectances with blank lines between the blocks",
          "[cgats]") {
    const CgatsFile f = loadCgats(test::colord().dir().string() + "/ref/CIE-TCS.sp");
    CHECK(f.fields.size() == 96);
    CHECK(f.fields.front() == "SAMPLE_ID");
    const auto sets = spectraFromCgats(f, SpectrumUse::Reflectance);
    REQUIRE(sets.size() == 15);
    CHECK(sets[0].name == "TCS01");
    CHECK(sets[8].name == "TCS09");
    CHECK(sets[0].spectrum.at(360) == Approx(0.12));
}

TEST_CASE("the daylight basis file keeps the negative values of S1 and S2", "[cgats]") {
    const CgatsFile f = loadCgats(test::colord().dir().string() + "/ref/CIE-1986-daylight-SPD.cmf");
    const auto sets = spectraFromCgats(f, SpectrumUse::Basis);
    REQUIRE(sets.size() == 3);
    // CIE 15:2004, the daylight components: S0(560) = 100.0; at 590 nm S1 = -3.5, S2 = 2.1; at 600 nm S0 = 90.5, S1 = -5.8, S2 = 3.2.
    CHECK(sets[0].spectrum.at(560) == Approx(100.0));
    CHECK(sets[1].spectrum.at(590) == Approx(-3.5));
    CHECK(sets[2].spectrum.at(590) == Approx(2.1));
    CHECK(sets[0].spectrum.at(600) == Approx(90.5));
    CHECK(sets[1].spectrum.at(600) == Approx(-5.8));
    CHECK(sets[2].spectrum.at(600) == Approx(3.2));
}

TEST_CASE("every colord illuminant the library names reads as an emission spectrum covering 380-780 nm", "[cgats]") {
    for (const auto& name : cieIlluminantNames()) {
        INFO(name);
        const Spectrum s = test::colord().illuminant(name);
        CHECK(s.coversVisibleRange());
    }
}

TEST_CASE(
    "CGATS details the reader accepts: comments and CRLF and quoted strings with spaces and keywords after the format",
    "[cgats]") {
    const std::string text =
        "SPECT\r\n# a comment line\r\nDESCRIPTOR\t\"my lamp, measured\"  # trailing comment\r\nNUMBER_OF_FIELDS 3\r\n"
        "BEGIN_DATA_FORMAT\r\nSAMPLE_ID SPEC_380 SPEC_780\r\nEND_DATA_FORMAT\r\nNUMBER_OF_SETS 1\r\n"
        "BEGIN_DATA\r\n\"lamp one\" 0.5 1.5\r\nEND_DATA\r\n";
    const CgatsFile f = parseCgats(text, "ok.sp");
    CHECK(f.keyword("DESCRIPTOR")->value == "my lamp, measured");
    const auto sets = spectraFromCgats(f, SpectrumUse::Emission);
    REQUIRE(sets.size() == 1);
    CHECK(sets[0].name == "lamp one");
    CHECK(sets[0].spectrum.at(580) == Approx(1.0));
    // ArgyllCMS writes other identifiers and quotes its keyword values.
    const CgatsFile argyll = parseCgats(
        "CTI3\nSPECTRAL_START_NM \"380.000000\"\nSPECTRAL_END_NM \"780.000000\"\n"
        "SPECTRAL_BANDS \"2\"\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_380 SPEC_780\nEND_DATA_FORMAT\n"
        "BEGIN_DATA\n1 0.25 0.75\nEND_DATA\n",
        "argyll.ti3");
    CHECK(argyll.identifier == "CTI3");
    CHECK(spectraFromCgats(argyll, SpectrumUse::Reflectance)[0].spectrum.at(480) == Approx(0.375));
}
