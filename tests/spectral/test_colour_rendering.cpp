// The CIE 13.3 colour rendering index against CIE's published values for the F illuminants.
#include "lightlab/spectral/blackbody.hpp"
#include "lightlab/spectral/colour_rendering.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

TEST_CASE("Ra of F1-F12: CIE's published values within 0.5 (they are given as whole numbers)", "[cri][published]") {
    // CIE 15:2004, with the F illuminants (computed by the method of CIE 13.3): the general colour rendering index.
    struct Published {
        const char* name;
        double ra;
    };
    const Published published[] = {{"F1", 76}, {"F2", 64}, {"F3", 57}, {"F4", 51},  {"F5", 72},  {"F6", 59},
                                   {"F7", 90}, {"F8", 95}, {"F9", 90}, {"F10", 81}, {"F11", 83}, {"F12", 83}};
    for (const Published& p : published) {
        INFO(p.name);
        const ColourRendering r = colourRendering(test::colord().illuminant(p.name), test::colord());
        INFO("Ra " << r.ra);
        CHECK(r.ra == Approx(p.ra).margin(0.5));
    }
}

TEST_CASE("the reference: a blackbody below 5000 K and CIE daylight above - A and D65 render at Ra ≈ 100", "[cri]") {
    const ColourRendering a = colourRendering(test::colord().illuminant("A"), test::colord());
    CHECK_FALSE(a.daylightReference);
    CHECK(a.ra == Approx(100).margin(0.1));
    for (double r : a.special) CHECK(r == Approx(100).margin(0.2));
    CHECK(a.dc < 1e-4);
    const ColourRendering d65 = colourRendering(test::colord().illuminant("D65"), test::colord());
    CHECK(d65.daylightReference);
    CHECK(d65.ra == Approx(100).margin(0.1));
    // A blackbody is its own reference.
    const ColourRendering bb = colourRendering(blackbodySpectrum(3000), test::colord());
    CHECK(bb.ra == Approx(100).margin(1e-6));
}

TEST_CASE("CIE daylight from S0 S1 S2 at 6504 K reproduces the D65 table within 1 % from 380 to 780 nm",
          "[cri][published]") {
    const Spectrum d = daylightSpectrum(6504, test::colord().daylight());
    const Spectrum d65 = test::colord().illuminant("D65");
    const double scale = d65.at(560) / d.at(560);
    for (int l = 380; l <= 780; l += 5) {
        INFO(l);
        CHECK(d.at(l) * scale == Approx(d65.at(l)).epsilon(0.01));
    }
    CHECK_THROWS_AS(daylightSpectrum(3000, test::colord().daylight()), std::invalid_argument);
}
