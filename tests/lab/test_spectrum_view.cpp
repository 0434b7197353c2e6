// The spectrum tab's data (app/views/spectrum_view.hpp) and the inspector on scenes with spectra
// (docs/spectral.md#in-the-lab): the numbers are the model per wavelength (E34), checked against
// core's colorimetry of the same reflectance and light (a different code path) and CIE's published
// values, not against the code under test.
#include <catch2/catch.hpp>

#include <filesystem>

#include "app/views/inspection.hpp"
#include "app/views/spectrum_view.hpp"
#include "lab_test_scenes.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"

using namespace lightlab;
using namespace lightlab::lab;

namespace {

Scene preset(const std::string& file) {
    return loadScene((std::filesystem::path(LIGHTLAB_SOURCE_DIR) / "scenes" / file).string());
}

/// A pin on the first pixel (from the image's centre row) that sees the named object.
Pin pinOn(const Scene& scene, const std::string& object) {
    const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
    const int want = scene.findObject(object);
    REQUIRE(want >= 0);
    const int y = scene.height / 2;
    for (int x = 0; x < scene.width; ++x) {
        const PixelHit& h = hits.pixels[std::size_t(y) * std::size_t(scene.width) + std::size_t(x)];
        if (h.hit() && h.object == want && x > 0) {
            // A few pixels into the chip, away from its edge.
            const PixelHit& inside = hits.pixels[std::size_t(y) * std::size_t(scene.width) + std::size_t(x + 20)];
            return Pin{x + 20, y, inside};
        }
    }
    FAIL("no pixel sees " << object);
    return {};
}

/// Linear sRGB of a reflectance lit head-on by a light of luminance 1 (Lambert's n·l = 1):
/// colorimetry's surface XYZ (white Y = 100) through the sRGB matrix (E28, E29).
LinearRgb expectedChip(const Spectrum& reflectance, const Spectrum& light) {
    const SampledObserver observer(sharedColordData().cmf(), BandWidth::Nm1);
    return linearSrgbFromXyz(surfaceXyz(reflectance, light, observer));
}

}  // namespace

TEST_CASE("spectrum view: the inspector on a spectral scene shows the model per wavelength, not RGB numbers",
          "[spectrum]") {
    const Scene scene = preset("13-metamerism.json");
    const Pin left = pinOn(scene, "TCS01"), right = pinOn(scene, "metamer");
    const auto a = inspectPin(scene, left), b = inspectPin(scene, right);
    REQUIRE(a);
    REQUIRE(b);
    const LinearRgb expected =
        expectedChip(sharedColordData().testColourSample("TCS01"), sharedColordData().illuminant("D65"));
    // The white balance to D65's own white moves colours by about 1e-4 (docs/spectral.md#white-balance).
    CHECK(a->total.r == Approx(expected.r).margin(1e-3));
    CHECK(a->total.g == Approx(expected.g).margin(1e-3));
    CHECK(a->total.b == Approx(expected.b).margin(1e-3));
    CHECK(a->lights[0].diffuse.r == Approx(a->total.r).margin(1e-12));  // no ambient, no specular
    // The RGB model's numbers would be the file's diffuse colour (0.3, 0.2, 0.18): far from these.
    CHECK(std::abs(a->total.r - scene.objects[0].material.diffuse.r) > 0.05);
    // Metamers under D65: the same colour in the inspector too.
    CHECK(b->total.r == Approx(a->total.r).margin(2e-3));
    CHECK(b->total.g == Approx(a->total.g).margin(2e-3));
    CHECK(b->total.b == Approx(a->total.b).margin(2e-3));
    // Under F11 they part.
    const Scene& f11 = *scene.findVariant("F11")->scene;
    const auto fa = inspectPin(f11, left), fb = inspectPin(f11, right);
    CHECK(std::abs(fa->total.r - fb->total.r) + std::abs(fa->total.g - fb->total.g) > 0.02);
}

TEST_CASE("spectrum view: a scene without spectra keeps core's RGB result bit for bit", "[spectrum]") {
    const Scene scene = lab_tests::sphereWithSun(LightingModel::Phong);
    const Pin pin = pinOn(scene, "ball");
    const auto r = inspectPin(scene, pin);
    REQUIRE(r);
    const auto point = surfacePointOf(scene, pin);
    const ShadeResult rgb = shadeExplained(scene, *point);
    CHECK(r->total.r == rgb.total.r);
    CHECK(r->total.g == rgb.total.g);
    CHECK(r->total.b == rgb.total.b);
    const SpectrumView v = spectrumView(scene, &pin);
    CHECK_FALSE(v.spectral);
    CHECK(v.curves.empty());
}

TEST_CASE("spectrum view: the pinned chip's curves, XYZ and RGB, and its light's CIE colour figures", "[spectrum]") {
    const Scene scene = preset("13-metamerism.json");
    const Pin pin = pinOn(scene, "TCS01");
    const SpectrumView v = spectrumView(scene, &pin);
    REQUIRE(v.spectral);
    REQUIRE(v.hasPoint);
    CHECK(v.objectName == "TCS01");
    CHECK(v.nm.size() == 401);  // 380 ... 780 nm at 1 nm
    // x̄ ȳ z̄, one light, r_d, r_s, and r_d·I, r_s·I for that light.
    CHECK(v.curves.size() == 3 + 1 + 2 + 2);
    // ȳ peaks at 1.0 at 555 nm (CIE 1931); r_d is CIE's TCS01 (0.23 at 500 nm in colord's table).
    for (const SpectrumCurve& c : v.curves) {
        if (c.key == "y_bar") CHECK(c.values[555 - 380] == Approx(1.0).margin(1e-3));
        if (c.key == "r_d") CHECK(c.values[500 - 380] == Approx(sharedColordData().testColourSample("TCS01").at(500)));
    }
    const LinearRgb expected =
        expectedChip(sharedColordData().testColourSample("TCS01"), sharedColordData().illuminant("D65"));
    CHECK(v.rgbSpectral.r == Approx(expected.r).margin(1e-3));
    CHECK(v.rgbSpectral.g == Approx(expected.g).margin(1e-3));
    CHECK(v.rgbSpectral.b == Approx(expected.b).margin(1e-3));
    // Beside it the RGB model: the file's r_d (0.3, 0.2, 0.18) under a white light of 1, head-on.
    CHECK(v.rgbModel.r == Approx(0.3).margin(1e-9));
    CHECK(v.rgbModel.g == Approx(0.2).margin(1e-9));
    CHECK(v.rgbModel.b == Approx(0.18).margin(1e-9));
    // D65: x, y = 0.31271, 0.32902 and a CCT of about 6504 K (CIE 15:2004); Ra 100 (its own reference).
    REQUIRE(v.lights.size() == 1);
    REQUIRE(v.lights[0].known);
    CHECK(v.lights[0].summary.xy5.x == Approx(0.31271).margin(2e-4));
    CHECK(v.lights[0].summary.xy5.y == Approx(0.32902).margin(2e-4));
    CHECK(v.lights[0].summary.cct1.kelvin == Approx(6504).margin(5));
    CHECK(v.lights[0].summary.rendering.ra == Approx(100).margin(0.1));
}

TEST_CASE("spectrum view: colour rendering's F11 has CIE's Ra 83", "[spectrum]") {
    const Scene scene = preset("14-colour-rendering.json");
    const Scene& f11 = *scene.findVariant("F11")->scene;
    const LightColour c = lightColour(f11, 0);
    REQUIRE(c.known);
    CHECK(c.summary.rendering.ra == Approx(83).margin(0.5));  // CIE 15:2004's table of the F illuminants
}
