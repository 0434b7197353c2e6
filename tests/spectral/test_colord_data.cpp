// Finding colord's data at run time, and names that are not known.
#include "lightlab/errors.hpp"
#include "lightlab/spectral/colord_data.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

TEST_CASE("LIGHTLAB_COLORD_DIR chooses the data folder - a missing one says so and how to get it", "[colord]") {
    test::ScratchDir dir("colord-dir");
    {
        const test::ScopedEnv env("LIGHTLAB_COLORD_DIR", dir.string());
        CHECK(colordDataDir() == std::filesystem::path(dir.string()));
        // The folder exists but holds no tables: the first file missing is named.
        const std::string m = test::errorOf([] { ColordData::open(); });
        CHECK(m.find("cmf/CIE1931-2deg-XYZ.cmf: no such file") != std::string::npos);
        CHECK(m.find("colord-data") != std::string::npos);
    }
    {
        const test::ScopedEnv env("LIGHTLAB_COLORD_DIR", (dir / "nowhere").string());
        const std::string m = test::errorOf([] { colordDataDir(); });
        CHECK(m.find((dir / "nowhere").string() + ": LIGHTLAB_COLORD_DIR: the colord data folder does not exist") == 0);
        CHECK(m.find("install the Debian package colord-data") != std::string::npos);
    }
}

TEST_CASE("a copy of colord's folder elsewhere is read through LIGHTLAB_COLORD_DIR and a broken table there is named",
          "[colord]") {
    test::ScratchDir dir("colord-copy");
    std::filesystem::copy(test::colord().dir(), dir, std::filesystem::copy_options::recursive);
    const test::ScopedEnv env("LIGHTLAB_COLORD_DIR", dir.string());
    CHECK(ColordData::open().testColourSamples().size() == 14);
    test::writeFile(dir / "illuminant/CIE-F2.sp",
                    "SPECT\nBEGIN_DATA_FORMAT\nSPEC_380 SPEC_780\nEND_DATA_FORMAT\nBEGIN_DATA\n1 -1\nEND_DATA\n");
    const std::string m = test::errorOf([] { ColordData::open().illuminant("F2"); });
    CHECK(m.find("CIE-F2.sp: line 6, SPEC_780: spectral power -1 at 780 nm is negative") != std::string::npos);
}

TEST_CASE("unknown illuminant and sample names are errors listing the known ones", "[colord]") {
    const std::string m = test::errorOf([] { test::colord().illuminant("D66"); });
    CHECK(m.find("'D66' is not a known CIE illuminant") != std::string::npos);
    CHECK(m.find("A, D50, D65, E, F1") != std::string::npos);
    CHECK(test::errorOf([] {
              test::colord().testColourSample("TCS15");
          }).find("'TCS15' is not a CIE 13.3 test-colour sample") != std::string::npos);
    CHECK(test::errorOf([] { test::colord().illuminant("d65"); }).empty());  // names are case-insensitive
    CHECK(&test::colord().testColourSample("tcs9") == &test::colord().testColourSample("TCS09"));
    CHECK(isCieIlluminantName("f11"));
    CHECK_FALSE(isCieIlluminantName("F13"));
}
