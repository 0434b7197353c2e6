// The model per wavelength (E34): closed forms and values computed by other means than the code
// under test (colorimetry's own sums, the published sRGB matrix).
#include <cmath>

#include "lightlab/spectral/ciede2000.hpp"
#include "spectral_scene_helpers.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

Scene parse(const std::string& json) { return parseScene(json, "s.json"); }

/// IEC 61966-2-1's printed XYZ → linear sRGB matrix (four decimals): independent of the code's matrix.
Color publishedSrgb(double X, double Y, double Z) {
    return {3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
            0.0557 * X - 0.2040 * Y + 1.0570 * Z};
}

}  // namespace

TEST_CASE("the model per wavelength: the equal-energy illuminant on a constant reflectance gives its white point",
          "[model]") {
    // E has x = y = 1/3: XYZ = ρ (1, 1, 1) with the light's Y = 1 (E34's normalisation), so that
    // RGB = ρ times the row sums of the sRGB matrix (1.2048, 0.9484, 0.9087).
    for (const char* band : {"1", "5", "10", "20"}) {
        INFO("band " << band);
        const Scene s = parse(oneLightScene(R"("spectrum": "E")", R"("diffuse": [0.5, 0.5, 0.5])", "[0, 0, 1]",
                                            std::string(R"(, "spectral": {"band_nm": )") + band + "}"));
        const SpectralShade r = shadeFront(s);
        CHECK(r.xyzTotal.Y == Approx(0.5).epsilon(1e-12));  // the luminance is exact at every band width
        // x = y = 1/3 holds for sums at 1 and 5 nm (within 2e-5, docs/spectral.md); at 10 and 20 nm
        // the sums of x̄ and z̄ drift from ȳ's (0.4 % for z̄ at 20 nm).
        if (std::string(band) == "10" || std::string(band) == "20") continue;
        CHECK(r.xyzTotal.X == Approx(0.5).epsilon(2e-3));
        CHECK(r.xyzTotal.Z == Approx(0.5).epsilon(2e-3));
        const Color expected = publishedSrgb(0.5, 0.5, 0.5);
        CHECK(r.rgbTotal.r == Approx(expected.r).margin(3e-3));
        CHECK(r.rgbTotal.g == Approx(expected.g).margin(3e-3));
        CHECK(r.rgbTotal.b == Approx(expected.b).margin(3e-3));
    }
}

TEST_CASE("the model per wavelength: D65 at 60 degrees on a grey surface is grey, cos 60 times the reflectance",
          "[model]") {
    // D65 is sRGB's white: (1, 1, 1) within 1e-3 (docs/spectral.md#srgb); Lambert's cos θ = 0.5.
    const Scene s = parse(oneLightScene(R"("spectrum": "D65", "intensity": [2, 2, 2])", R"("diffuse": [0.8, 0.8, 0.8])",
                                        "[0, 0.8660254037844386, 0.5]"));
    const SpectralShade r = shadeFront(s);
    for (int c = 0; c < 3; ++c) CHECK(r.rgbTotal[c] == Approx(2 * 0.8 * 0.5).margin(2e-3));
    CHECK(r.xyzTotal.Y == Approx(0.8).epsilon(1e-12));
}

TEST_CASE(
    "the model per wavelength: one light on a TCS equals the surface colour of colorimetry times Lambert's factor",
    "[model]") {
    // surfaceXyz (colorimetry.hpp) sums r S x̄ with the white under S at Y = 100; the light of
    // luminance 1 at cos θ = 0.6 gives 0.6 of it (E34 for one light, w_d = cos θ).
    for (const char* light : {"F2", "A", "F11"}) {
        for (const BandWidth band : {BandWidth::Nm1, BandWidth::Nm5, BandWidth::Nm20}) {
            INFO(light << " at " << int(band) << " nm");
            const std::string bandNm = std::to_string(int(band));
            const Scene s = parse(oneLightScene(std::string(R"("spectrum": ")") + light + "\"",
                                                R"("diffuse_spectrum": "TCS09", "specular": [0, 0, 0])",
                                                "[0, 0.8, 0.6]", R"(, "spectral": {"band_nm": )" + bandNm + "}"));
            const SampledObserver observer(colord().cmf(), band);
            const Xyz xyz = surfaceXyz(colord().testColourSample("TCS09"), colord().illuminant(light), observer);
            const LinearRgb expected = linearSrgbFromXyz(xyz);
            const SpectralShade r = shadeFront(s);
            CHECK(r.xyzTotal.Y == Approx(0.6 * xyz.Y / 100).epsilon(1e-9));
            CHECK(r.rgbTotal.r == Approx(0.6 * expected.r).epsilon(1e-9));
            CHECK(r.rgbTotal.g == Approx(0.6 * expected.g).epsilon(1e-9));
            CHECK(r.rgbTotal.b == Approx(0.6 * expected.b).epsilon(1e-9));
        }
    }
}

TEST_CASE("the model per wavelength: a light's spectrum is scaled to the luminance of its intensity", "[model]") {
    // IEC 61966-2-1's luminance weights 0.2126, 0.7152, 0.0722: [1, 0.5, 0.2] has Y = 0.58464.
    const Scene s = parse(oneLightScene(R"("spectrum": "F2", "intensity": [1, 0.5, 0.2])", R"("diffuse": [1, 1, 1])"));
    CHECK(shadeFront(s).xyzTotal.Y == Approx(0.58464).epsilon(2e-4));
}

TEST_CASE("the model per wavelength: with a white balance to the light itself, a white surface is sRGB white",
          "[model]") {
    // The adaptation takes the adapted white to D65's (E30), and D65's white is R = G = B = 1 (E29).
    for (const char* method : {"von-kries", "bradford"}) {
        INFO(method);
        const Scene s = parse(
            oneLightScene(R"("spectrum": "A")", R"("diffuse": [1, 1, 1])", "[0, 0, 1]",
                          std::string(R"(, "spectral": {"white_balance": ")") + method + R"(", "adapted_to": "A"})"));
        const SpectralShade r = shadeFront(s);
        for (int c = 0; c < 3; ++c) CHECK(r.rgbTotal[c] == Approx(1.0).epsilon(1e-9));
    }
    // Without it A is orange: more red than blue (its x = 0.4476).
    const SpectralShade plain = shadeFront(parse(oneLightScene(R"("spectrum": "A")", R"("diffuse": [1, 1, 1])")));
    CHECK(plain.rgbTotal.r > 1.2);
    CHECK(plain.rgbTotal.b < 0.5);
}

TEST_CASE("the model per wavelength: the terms add up per wavelength, the ambient term is r_d times I_a", "[model]") {
    // Ambient D65 of luminance 0.1 on a constant 0.5: XYZ Y = 0.05, RGB ≈ 0.05 grey; the light behind
    // the surface adds nothing.
    const Scene s = parse(oneLightScene(R"("spectrum": "F11")", R"("diffuse": [0.5, 0.5, 0.5])", "[0, 0, -1]",
                                        R"(, "ambient": [0.1, 0.1, 0.1], "spectral": {"ambient": "D65"})"));
    const SpectralShade r = shadeFront(s);
    CHECK(r.xyzAmbient.Y == Approx(0.05).epsilon(1e-12));
    CHECK(r.xyzDiffuse.Y == 0.0);
    for (int c = 0; c < 3; ++c) CHECK(r.rgbTotal[c] == Approx(0.05).margin(1e-4));
}

TEST_CASE(
    "the model per wavelength: the integrated colours equal the sum per wavelength (the linearity the fast path uses)",
    "[model]") {
    const Scene s = parse(R"({"model": "blinn-phong", "camera": {"position": [0, 0, 8]}, "ambient": [0.05, 0.05, 0.05],
      "lights": [{"type": "point", "position": [2, 1.5, 2], "intensity": [0.6, 0.2, 0.2], "spectrum": "blackbody:2000",
                  "attenuation": [1, 0.2, 0.1]},
                 {"type": "spot", "position": [-1.5, 2, 3], "axis": [0.6, -0.8, -3], "cutoff_deg": 40, "exponent": 5,
                  "spectrum": "F2"}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS03", "specular": [0.5, 0.5, 0.5]}}]})");
    const SpectralFrame frame(s);
    const SpectralPalette palette(frame);
    const Scene geometric = geometricScene(s);
    for (const Vec3 n : {Vec3(0, 0, 1), Vec3(0.6, 0, 0.8), Vec3(-0.36, 0.48, 0.8), Vec3(0.48, 0.6, 0.64)}) {
        const SurfacePointT<double> point{n, n, geometric.objects[0].material};
        const ShadeResult w = shadeExplained(geometric, point);
        for (const Term term : {Term::Ambient, Term::Diffuse, Term::Specular, Term::Total}) {
            const Color a = shadeSpectralTerm(frame, w, 0, term), b = paletteTerm(palette, w, 0, term);
            for (int c = 0; c < 3; ++c) CHECK(a[c] == Approx(b[c]).margin(1e-12));
        }
    }
}

TEST_CASE("the model per wavelength: the band width's error shrinks toward the 1 nm reference", "[model]") {
    // ΔE00 of TCS01-TCS08 lit by F11 (a line spectrum), each band width against 1 nm: 0 at 1 nm
    // itself, and smaller at 5 nm than at 20 nm, where the sums miss F11's lines.
    auto xyzOf = [](const std::string& material, int band) {
        return shadeFront(
                   parseScene(oneLightScene(R"("spectrum": "F11")", material + R"(, "specular": [0, 0, 0])",
                                            "[0, 0, 1]", R"(, "spectral": {"band_nm": )" + std::to_string(band) + "}"),
                              "s.json"))
            .xyzTotal;
    };
    auto meanDeltaE = [&](int band) {
        const Xyz white = xyzOf(R"("diffuse": [1, 1, 1])", 1);
        double sum = 0;
        for (int i = 1; i <= 8; ++i) {
            const std::string tcs = R"("diffuse_spectrum": "TCS0)" + std::to_string(i) + "\"";
            sum += deltaE2000(xyzOf(tcs, band), xyzOf(tcs, 1), white);
        }
        return sum / 8;
    };
    CHECK(meanDeltaE(1) == 0.0);
    CHECK(meanDeltaE(5) < meanDeltaE(20));
    CHECK(meanDeltaE(5) < 1.0);
}
