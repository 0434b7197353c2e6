// Chromaticities of the CIE illuminants against CIE's published values, and linear sRGB.
#include "lightlab/spectral/colorimetry.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

namespace {
Chromaticity xyOf(const std::string& name, BandWidth band) {
    return chromaticity(lightXyz(test::colord().illuminant(name), SampledObserver(test::colord().cmf(), band)));
}
}  // namespace

TEST_CASE("A and D65 and E at 5 nm: CIE 15:2004's x y within 2e-5 - D50 (3-digit data in colord) within 1e-4",
          "[colorimetry][published]") {
    // CIE 15:2004 (and ISO 11664-2): A (0.44757, 0.40745), D65 (0.31271, 0.32902),
    // D50 (0.34567, 0.35850); E is (1/3, 1/3) by definition. CIE tabulates at 5 nm. colord's D50
    // file holds three significant digits only (0.245 for CIE's 24.488 at 380 nm): a wider margin.
    struct Published {
        const char* name;
        double x, y;
    };
    for (const Published p : {Published{"A", 0.44757, 0.40745}, Published{"D65", 0.31271, 0.32902},
                              Published{"D50", 0.34567, 0.35850}, Published{"E", 1.0 / 3, 1.0 / 3}}) {
        INFO(p.name);
        const Chromaticity c = xyOf(p.name, BandWidth::Nm5);
        const double margin = std::string(p.name) == "D50" ? 1e-4 : 2e-5;
        CHECK(c.x == Approx(p.x).margin(margin));
        CHECK(c.y == Approx(p.y).margin(margin));
    }
}

TEST_CASE("A and D65 at the 1 nm reference (CMF interpolated linearly): within 6e-5 of CIE's values",
          "[colorimetry][published]") {
    const Chromaticity a = xyOf("A", BandWidth::Nm1), d65 = xyOf("D65", BandWidth::Nm1);
    CHECK(a.x == Approx(0.44757).margin(6e-5));
    CHECK(a.y == Approx(0.40745).margin(6e-5));
    CHECK(d65.x == Approx(0.31271).margin(6e-5));
    CHECK(d65.y == Approx(0.32902).margin(6e-5));
}

TEST_CASE("F2 F7 F11 at 5 nm: CIE 15:2004's x y within 3e-4 (their mercury lines)", "[colorimetry][published]") {
    // CIE 15:2004, the colorimetric data of the F illuminants: F2 (0.37208, 0.37529), F7 (0.31292, 0.32933), F11 (0.38052, 0.37713).
    struct Published {
        const char* name;
        double x, y;
    };
    for (const Published p :
         {Published{"F2", 0.37208, 0.37529}, Published{"F7", 0.31292, 0.32933}, Published{"F11", 0.38052, 0.37713}}) {
        INFO(p.name);
        const Chromaticity c = xyOf(p.name, BandWidth::Nm5);
        CHECK(c.x == Approx(p.x).margin(3e-4));
        CHECK(c.y == Approx(p.y).margin(3e-4));
    }
}

TEST_CASE("every band width gives A's chromaticity within 1e-3 and only 1 5 10 20 nm are offered", "[colorimetry]") {
    for (BandWidth b : {BandWidth::Nm1, BandWidth::Nm5, BandWidth::Nm10, BandWidth::Nm20}) {
        const Chromaticity c = xyOf("A", b);
        CHECK(c.x == Approx(0.44757).margin(1e-3));
        CHECK(c.y == Approx(0.40745).margin(1e-3));
    }
    CHECK(bandWidthFromNm(10, "band_nm") == BandWidth::Nm10);
    CHECK(test::errorOf([] { bandWidthFromNm(3, "band_nm"); }).find("band_nm: 3 nm is not a band width") !=
          std::string::npos);
}

TEST_CASE("normalisation: a light has Y = 100 and so has the perfect white under it - a grey of 0.5 has Y = 50",
          "[colorimetry]") {
    const SampledObserver o(test::colord().cmf(), BandWidth::Nm1);
    const Spectrum f11 = test::colord().illuminant("F11");
    CHECK(lightXyz(f11.scaled(37), o).Y == Approx(100));
    const Spectrum white({380, 780}, {1, 1}), grey({380, 780}, {0.5, 0.5});
    const Xyz w = surfaceXyz(white, f11, o), g = surfaceXyz(grey, f11, o), l = lightXyz(f11, o);
    CHECK(w.Y == Approx(100));
    CHECK(w.X == Approx(l.X));
    CHECK(g.Y == Approx(50));
    CHECK_THROWS_AS(lightXyz(Spectrum({380, 780}, {0, 0}), o), std::invalid_argument);
}

TEST_CASE("the sRGB matrix made from the IEC 61966-2-1 primaries matches the standard's printed matrix to 5e-4",
          "[colorimetry][published]") {
    // IEC 61966-2-1:1999, equation (F.8) / section 5.2: the XYZ -> linear RGB matrix, four decimals.
    const double printed[3][3] = {{3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
    const Mat3 m = xyzToLinearSrgbMatrix();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(m.m[i][j] == Approx(printed[i][j]).margin(5e-4));
    // D65 itself is white: R = G = B = 1 within 1e-3 (its x, y differ from sRGB's 0.3127, 0.3290 by 1e-5).
    const LinearRgb rgb = linearSrgbFromXyz(
        lightXyz(test::colord().illuminant("D65"), SampledObserver(test::colord().cmf(), BandWidth::Nm5)));
    CHECK(rgb.r == Approx(1).margin(1e-3));
    CHECK(rgb.g == Approx(1).margin(1e-3));
    CHECK(rgb.b == Approx(1).margin(1e-3));
    // The primaries' chromaticities come back from the inverse matrix's columns.
    const Mat3 toXyz = inverse(m);
    const Chromaticity red = chromaticity(Xyz{toXyz.m[0][0], toXyz.m[1][0], toXyz.m[2][0]});
    CHECK(red.x == Approx(0.64).margin(1e-12));
    CHECK(red.y == Approx(0.33).margin(1e-12));
}
