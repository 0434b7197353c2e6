// The ten real IES files of data/ies (SOURCES.md): nine load with the facts their text states, the
// tenth is rejected with a message naming the file and the line.
#include <cmath>
#include <numbers>

#include "lightlab/errors.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
using lightlab::test::iesPath;

namespace {

/// The flux by the trapezoid rule on I(θ) sin θ over the file's own angles, C-planes averaged with
/// trapezoid weights: the quadrature SOURCES.md used for its reference figures. Independent of
/// core's flux code (it reads the raw candela values).
double trapezoidFluxTypeC(const IesFile& f) {
    const auto& v = f.verticalDeg;
    const auto& h = f.horizontalDeg;
    const double k = std::numbers::pi / 180;
    auto ring = [&](std::size_t row) {  // ∫ I sin θ dθ by trapezoids
        double s = 0;
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
            s += 0.5 * (v[i + 1] - v[i]) * k *
                 (f.candela[row * v.size() + i] * std::sin(v[i] * k) +
                  f.candela[row * v.size() + i + 1] * std::sin(v[i + 1] * k));
        return s;
    };
    if (h.size() == 1) return 2 * std::numbers::pi * ring(0) * f.candelaScale();
    double s = 0;  // mean over the given C range (a symmetric range stands for the whole circle)
    for (std::size_t j = 0; j + 1 < h.size(); ++j) s += 0.5 * (h[j + 1] - h[j]) * (ring(j) + ring(j + 1));
    return 2 * std::numbers::pi * s / (h.back() - h.front()) * f.candelaScale();
}

}  // namespace

TEST_CASE("the LM-63-1995 ERCO downlight: axial, Latin-1 keyword, circular opening", "[ies][real]") {
    const IesFile f = loadIes(iesPath("erco_lightcast_downlight_defined_spot.ies"));
    CHECK(f.edition == IesEdition::LM63_1995);
    CHECK(f.lampCount == 1);
    CHECK(f.lumensPerLamp == 2200);
    CHECK(f.verticalDeg.size() == 19);
    CHECK(f.horizontalDeg.size() == 1);
    CHECK(f.inputWatts == 35);
    CHECK(f.width == Approx(-0.097));
    CHECK(f.luminousOpening().find("circle") != std::string::npos);
    // The 0xB0 byte (Latin-1 "°") arrives as UTF-8.
    REQUIRE(f.keyword("LAMPCAT"));
    CHECK(*f.keyword("LAMPCAT") == "HIPAR-L30 35W 30\xC2\xB0");
    CHECK(f.keyword("DATE").value_or("") == "02.12.2004");  // a non-standard keyword is kept
    CHECK(f.candela[0] == 7399.9);
    CHECK(f.candela[18] == 0.0);
    CHECK(symmetryOf(f) == IesSymmetry::Axial);
}

TEST_CASE("the LM-63-1995 T5HO overhead: 8 lamps, feet, quadrant symmetric", "[ies][real]") {
    const IesFile f = loadIes(iesPath("hew_t5ho_cable_overhead.ies"));
    CHECK(f.edition == IesEdition::LM63_1995);
    CHECK(f.lampCount == 8);
    CHECK(f.lumensPerLamp == 5000);
    CHECK(f.declaredLampLumens() == 40000);
    CHECK(f.unitsType == 1);
    CHECK(f.width == Approx(2.083));
    CHECK(f.length == Approx(4.0));
    CHECK(f.horizontalDeg == std::vector<double>{0, 22.5, 45, 67.5, 90});
    CHECK(symmetryOf(f) == IesSymmetry::Quadrant);
    CHECK(f.candela[19] == 19229);  // first value of the C22.5 row
    CHECK(f.inputWatts == 432);
}

TEST_CASE("the LM-63-2002 bollard: non-uniform angles to 180, a long line, a vertical cylinder", "[ies][real]") {
    const IesFile f = loadIes(iesPath("hew_bollard.ies"));
    CHECK(f.edition == IesEdition::LM63_2002);
    CHECK(f.verticalDeg.size() == 35);
    CHECK(f.verticalDeg[13] == 62.5);
    CHECK(f.verticalDeg.back() == 180);
    CHECK(f.luminousOpening().find("vertical cylinder") != std::string::npos);
    CHECK(f.candela[7] == 944);
}

TEST_CASE("the IESNA91 Lithonia lamphead: commas, one header number per line", "[ies][real]") {
    const IesFile f = loadIes(iesPath("lithonia_esg_lamphead_star_focused.ies"));
    CHECK(f.edition == IesEdition::LM63_1991);
    CHECK(f.lumensPerLamp == 68);
    CHECK(f.verticalDeg.size() == 37);
    CHECK(f.verticalDeg[1] == 2.5);
    CHECK(f.horizontalDeg == std::vector<double>{0, 22.5, 45, 67.5, 90});
    CHECK(f.inputWatts == Approx(5.4));
    CHECK(f.candela[37] == 166);                    // the C22.5 row starts again at 166 cd
    CHECK(f.keyword("MORE").has_value() == false);  // [MORE] joins the previous keyword...
    CHECK(f.keyword("LAMP").value_or("").find("\n6 VOLTS DC") != std::string::npos);  // ...as a new line
}

TEST_CASE("the 1986 ERCO file: no version line, free text, multiplier 2.2, END and Ctrl-Z", "[ies][real]") {
    const IesFile f = loadIes(iesPath("erco_double_focus_lm63_1986_defined_diffuse.ies"));
    CHECK(f.edition == IesEdition::LM63_1986);
    CHECK(f.versionLine.empty());
    CHECK(f.freeText.size() == 9);
    CHECK(f.freeText[0] == "ERCO Leuchten GmbH");
    CHECK(f.keywords.empty());
    CHECK(f.candelaMultiplier == 2.2);
    CHECK(f.candelaScale() == Approx(2.2));
    CHECK(f.candela.size() == 19);
    CHECK(f.candela[0] == Approx(681.879276637));
    CHECK(f.warnings.empty());
}

TEST_CASE("the Ledalite pendant: the invalid tag IESNA95 and a bracket-less line are tolerated and reported",
          "[ies][real]") {
    const IesFile f = loadIes(iesPath("ledalite_pendant_radiance_examp1.ies"));
    CHECK(f.edition == IesEdition::LM63_1995);
    CHECK(f.versionLine == "IESNA95");
    CHECK(f.lampCount == 2);
    CHECK(f.declaredLampLumens() == 5800);
    CHECK(f.verticalDeg.size() == 73);
    CHECK(f.horizontalDeg.size() == 5);
    CHECK(f.freeText.size() == 1);  // the SCCSid line
    bool warnedAboutTag = false;
    for (const auto& w : f.warnings) warnedAboutTag |= w.find("IESNA95") != std::string::npos;
    CHECK(warnedAboutTag);
    CHECK(f.candela[36] == 0.0);    // C0, 90°: nothing sideways
    CHECK(f.candela[72] == 801.4);  // C0, 180°: the uplight part
}

TEST_CASE("the LM-63-2002 AEL roadway file: CRLF, user keywords, bilateral 0-180", "[ies][real]") {
    const IesFile f = loadIes(iesPath("ael_asa_roadway_ASA_15M_R2.ies"));
    CHECK(f.edition == IesEdition::LM63_2002);
    CHECK(f.verticalDeg.size() == 37);
    CHECK(f.horizontalDeg.size() == 73);
    CHECK(f.keyword("_LAMPLUMENS").value_or("") == "13000");
    CHECK(f.keyword("TESTLAB").value_or("") == "ACUITY BRANDS LIGHTING CONYERS LAB");
    CHECK(symmetryOf(f) == IesSymmetry::BilateralC0);
    CHECK(f.candela.size() == 37u * 73u);
    CHECK(f.candela[0] == 1666);
    CHECK(f.warnings.empty());
}

TEST_CASE("the MDL rim light: absolute photometry (lumens -1), no final newline", "[ies][real]") {
    const IesFile f = loadIes(iesPath("mdl_rimlight_example_modules.ies"));
    CHECK(f.absolutePhotometry());
    CHECK(f.declaredLampLumens() == 0);
    CHECK(f.verticalDeg.size() == 16);
    CHECK(f.candela.size() == 16);
    CHECK(f.candela[7] == 10.0);
    CHECK(f.candela.back() == 0.0);  // the last number, not followed by a line break
}

TEST_CASE("the MDL type B file: photometric type 2, angles -90..90, CRLF", "[ies][real]") {
    const IesFile f = loadIes(iesPath("mdl_typeB_test.ies"));
    CHECK(f.photometricType == 2);
    CHECK(f.verticalDeg == std::vector<double>{-90, 90});
    CHECK(f.horizontalDeg == std::vector<double>{-90, -45, 0, 45, 90});
    CHECK(f.candela == std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0});
    const GoniometricTable t = goniometricTableFromIes(f);
    CHECK(t.system == PhotometricSystem::TypeB);
}

TEST_CASE("the MDL file with a format error is rejected, naming the file, the line and what was expected",
          "[ies][real]") {
    const std::string path = iesPath("mdl_typeB_test_file_format_error.ies");
    const std::string message = lightlab::test::errorOf([&] { loadIes(path); });
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find("line 3") != std::string::npos);
    CHECK(message.find("'file' is not a number") != std::string::npos);
    CHECK(message.find("number of lamps") != std::string::npos);
}

TEST_CASE("the integrated flux of every real file is below its lamp lumens and near SOURCES.md's figures",
          "[ies][real][flux]") {
    struct Case {
        const char* file;
        double sourcesFlux;  // SOURCES.md's approximate figure (trapezoid rule), lm
    };
    const Case cases[] = {
        {"erco_lightcast_downlight_defined_spot.ies", 1878},
        {"hew_t5ho_cable_overhead.ies", 36901},
        {"hew_bollard.ies", 2556},
        {"lithonia_esg_lamphead_star_focused.ies", 32.8},
        {"erco_double_focus_lm63_1986_defined_diffuse.ies", 1294},
        {"ledalite_pendant_radiance_examp1.ies", 5294},
        {"ael_asa_roadway_ASA_15M_R2.ies", 9559},
        {"mdl_rimlight_example_modules.ies", 18.9},
    };
    for (const Case& c : cases) {
        INFO(c.file);
        const IesFile f = loadIes(iesPath(c.file));
        const double flux = luminousFlux(goniometricTableFromIes(f));
        // Our own trapezoid rule on I sin θ reproduces SOURCES.md's numbers: the same quadrature.
        CHECK(trapezoidFluxTypeC(f) == Approx(c.sourcesFlux).epsilon(0.006));
        // The exact integral of the bilinear table differs from it by the quadrature error only
        // (3 % for the narrow 5°-sampled ERCO spot, below 1 % for the others).
        CHECK(flux == Approx(c.sourcesFlux).epsilon(0.035));
        // A luminaire cannot emit more than its lamps (relative photometry).
        if (f.declaredLampLumens() > 0) CHECK(flux < f.declaredLampLumens());
    }
}
