// White balance: the Bradford and von Kries matrices against Lindbloom's published ones.
#include "lightlab/spectral/colorimetry.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;

namespace {
// The reference whites of B. Lindbloom's tables (brucelindbloom.com, "Chromatic Adaptation").
const Xyz kD65{95.047, 100.0, 108.883}, kD50{96.422, 100.0, 82.521};
}  // namespace

TEST_CASE("Bradford and von Kries from D65 to D50: Lindbloom's published matrices to 1e-7",
          "[white-balance][published]") {
    const double bradford[3][3] = {
        {1.0478112, 0.0228866, -0.0501270}, {0.0295424, 0.9904844, -0.0170491}, {-0.0092345, 0.0150436, 0.7521316}};
    const double vonKries[3][3] = {
        {1.0160803, 0.0552297, -0.0521326}, {0.0060666, 0.9955661, -0.0012235}, {0.0, 0.0, 0.7578869}};
    const Mat3 b = chromaticAdaptation(kD65, kD50, WhiteBalance::Bradford);
    const Mat3 v = chromaticAdaptation(kD65, kD50, WhiteBalance::VonKries);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            CHECK(b.m[i][j] == Approx(bradford[i][j]).margin(1e-7));
            CHECK(v.m[i][j] == Approx(vonKries[i][j]).margin(1e-7));
        }
}

TEST_CASE("a white balance takes the source white to the target white and none changes nothing", "[white-balance]") {
    const SampledObserver o(test::colord().cmf(), BandWidth::Nm5);
    const Xyz a = lightXyz(test::colord().illuminant("A"), o), d65 = lightXyz(test::colord().illuminant("D65"), o);
    for (WhiteBalance m : {WhiteBalance::VonKries, WhiteBalance::Bradford}) {
        const Xyz w = chromaticAdaptation(a, d65, m).apply(a);
        CHECK(w.X == Approx(d65.X).epsilon(1e-12));
        CHECK(w.Y == Approx(d65.Y).epsilon(1e-12));
        CHECK(w.Z == Approx(d65.Z).epsilon(1e-12));
        // Under A, balanced to D65, a white surface is white in sRGB.
        const LinearRgb rgb = linearSrgbFromXyz(w);
        CHECK(rgb.r == Approx(1).margin(1e-3));
        CHECK(rgb.b == Approx(1).margin(1e-3));
    }
    const Xyz c{10, 20, 30};
    const Xyz same = chromaticAdaptation(a, d65, WhiteBalance::None).apply(c);
    CHECK(same.X == 10);
    CHECK(same.Z == 30);
}
