// The spectral presets (scenes/13-metamerism.json, 14-colour-rendering.json, 15-rgb-vs-spectral.json):
// what each one claims, computed with core's colorimetry from the scene file itself (docs/spectral.md,
// "In the lab"), and the fast path against the per-wavelength explained path (E34) on every variant.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lightlab/fast/fast_renderer.hpp"
#include "lightlab/spectral/ciede2000.hpp"
#include "lightlab/spectral/colorimetry.hpp"
#include "lightlab/spectral/correlated_colour_temperature.hpp"
#include "spectral_scene_helpers.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

Scene preset(const std::string& file) {
    return loadScene((std::filesystem::path(LIGHTLAB_SOURCE_DIR) / "scenes" / file).string());
}

const Spectrum& diffuseOf(const Scene& scene, const std::string& object) {
    const int i = scene.findObject(object);
    REQUIRE(i >= 0);
    REQUIRE(scene.objects[std::size_t(i)].material.diffuseSpectrum);
    return scene.objects[std::size_t(i)].material.diffuseSpectrum->spectrum;
}

/// ΔE00 of two reflectances under a light, both seen against the light's own white (the perfect
/// reflector under it): the eye adapted to the light, as the preset's white balance shows it.
double deltaE00Under(const Spectrum& a, const Spectrum& b, const Spectrum& light) {
    const SampledObserver observer(colord().cmf(), BandWidth::Nm1);
    const Xyz white = lightXyz(light, observer);
    return deltaE2000(surfaceXyz(a, light, observer), surfaceXyz(b, light, observer), white);
}

/// The largest difference of an 8-bit channel between the fast path and the explained path.
int largestLevelDifference(const Scene& scene, int size) {
    const HitBuffer hits = traceHitBuffer(scene, size, size);
    std::vector<Color> explained, fast;
    shadeBufferExplained(scene, hits, Term::Total, explained);
    fast::shadeBufferFast(scene, hits, Term::Total, fast);
    const auto a = toRgba8(scene, hits, explained, Term::Total), b = toRgba8(scene, hits, fast, Term::Total);
    int largest = 0;
    for (std::size_t i = 0; i < a.size(); i += 4)
        for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(a[i + c]) - int(b[i + c])));
    return largest;
}

}  // namespace

TEST_CASE("presets: the metamerism chips match under D65 (ΔE00 < 1) and part under A, F2 and F11", "[presets]") {
    const Scene scene = preset("13-metamerism.json");
    const Spectrum& tcs01 = diffuseOf(scene, "TCS01");
    const Spectrum& metamer = diffuseOf(scene, "metamer");
    // The first chip is CIE's TCS01 itself; the second a different reflectance (not a copy).
    CHECK(tcs01.at(500) == Approx(colord().testColourSample("TCS01").at(500)));
    double largestGap = 0;
    for (double nm = 380; nm <= 780; nm += 5)
        largestGap = std::max(largestGap, std::abs(tcs01.at(nm) - metamer.at(nm)));
    CHECK(largestGap > 0.1);
    // The thresholds: ΔE00 about 1 is a just-noticeable difference; the metamers must be well below it
    // under D65 and clearly apart (at least 3) under the other lights the preset's variants offer.
    CHECK(deltaE00Under(tcs01, metamer, colord().illuminant("D65")) < 1.0);
    for (const char* light : {"A", "F2", "F11"}) {
        INFO("under " << light);
        CHECK(deltaE00Under(tcs01, metamer, colord().illuminant(light)) > 3.0);
    }
    // Every variant lights the chips with the light it is named after (what the lab's list says).
    for (const char* light : {"D65", "A", "F2", "F11"}) {
        const SceneVariant* v = scene.findVariant(light);
        REQUIRE(v != nullptr);
        REQUIRE(v->scene->lights.size() == 1);
        REQUIRE(v->scene->lights[0].spectrum);
        CHECK(v->scene->lights[0].spectrum->source.name == light);
    }
}

TEST_CASE("presets: colour rendering shows TCS01-TCS08 under A, D65, F2, F11 and a 4000 K blackbody", "[presets]") {
    const Scene scene = preset("14-colour-rendering.json");
    for (int i = 1; i <= 8; ++i) {
        const std::string name = "TCS0" + std::to_string(i);
        INFO(name);
        CHECK(diffuseOf(scene, name).at(600) == Approx(colord().testColourSample(name).at(600)));
    }
    for (const char* variant : {"A", "D65", "F2", "F11", "blackbody-4000"}) {
        INFO(variant);
        CHECK(scene.findVariant(variant) != nullptr);
    }
    // F11 and the blackbody of its correlated colour temperature: the same white, so that what differs
    // between the two variants is the colour rendering (the preset's description says so).
    const SampledObserver observer(colord().cmf(), BandWidth::Nm1);
    const Spectrum& f11 = scene.findVariant("F11")->scene->lights[0].spectrum->spectrum;
    const Spectrum& bb = scene.findVariant("blackbody-4000")->scene->lights[0].spectrum->spectrum;
    const CctResult cctF11 = correlatedColourTemperature(uv1960(lightXyz(f11, observer)), observer);
    const CctResult cctBb = correlatedColourTemperature(uv1960(lightXyz(bb, observer)), observer);
    CHECK(cctBb.kelvin == Approx(4000).margin(1));
    CHECK(std::abs(cctF11.kelvin - cctBb.kelvin) < 50);
}

TEST_CASE("presets: RGB against spectral gives every RGB colour as the linear sRGB of its spectrum", "[presets]") {
    const Scene scene = preset("15-rgb-vs-spectral.json");
    REQUIRE(isSpectral(scene));
    const SceneVariant* rgb = scene.findVariant("rgb");
    REQUIRE(rgb != nullptr);
    CHECK_FALSE(isSpectral(*rgb->scene));
    const SampledObserver observer(colord().cmf(), BandWidth::Nm1);
    const Spectrum d65 = colord().illuminant("D65");
    for (const SceneObject& object : rgb->scene->objects) {
        INFO(object.name);
        // A reflectance's RGB colour: its linear sRGB under D65, the white of sRGB (E29).
        const LinearRgb expected = linearSrgbFromXyz(surfaceXyz(diffuseOf(scene, object.name), d65, observer));
        CHECK(object.material.diffuse.r == Approx(expected.r).margin(2e-4));
        CHECK(object.material.diffuse.g == Approx(expected.g).margin(2e-4));
        CHECK(object.material.diffuse.b == Approx(expected.b).margin(2e-4));
    }
    REQUIRE(rgb->scene->lights.size() == scene.lights.size());
    for (std::size_t j = 0; j < scene.lights.size(); ++j) {
        INFO(scene.lights[j].name);
        // A light's RGB colour: the linear sRGB of its spectrum at the luminance of its intensity.
        const Color c = std::get<PointLight>(rgb->scene->lights[j].source).intensity;
        const double y = luminanceOf(c);
        const LinearRgb expected = linearSrgbFromXyz(lightXyz(scene.lights[j].spectrum->spectrum, observer));
        CHECK(c.r == Approx(expected.r * y).epsilon(1e-3));
        CHECK(c.g == Approx(expected.g * y).epsilon(1e-3));
        CHECK(c.b == Approx(expected.b * y).epsilon(1e-3));
    }
}

TEST_CASE("presets: on every spectral preset and variant the fast path agrees with the explained path within one level",
          "[presets][fast]") {
    for (const char* file : {"13-metamerism.json", "14-colour-rendering.json", "15-rgb-vs-spectral.json"}) {
        const Scene scene = preset(file);
        INFO(file);
        CHECK(largestLevelDifference(scene, 96) <= 1);
        for (const SceneVariant& v : scene.variants) {
            INFO("variant " << v.name);
            CHECK(largestLevelDifference(*v.scene, 96) <= 1);
        }
    }
}

#ifdef LIGHTLAB_EXECUTABLE
TEST_CASE("presets: every spectral preset and variant renders headless with `lightlab render` on both paths",
          "[presets][cli]") {
    ScratchDir dir("presets");
    for (const char* name : {"13-metamerism", "14-colour-rendering", "15-rgb-vs-spectral"}) {
        const std::string file = (std::filesystem::path(LIGHTLAB_SOURCE_DIR) / "scenes" / name).string() + ".json";
        const Scene scene = loadScene(file);
        std::vector<std::string> variants = {""};
        for (const SceneVariant& v : scene.variants) variants.push_back(v.name);
        for (const std::string& variant : variants)
            for (const char* impl : {"explained", "fast"}) {
                const std::filesystem::path png = dir / (std::string(name) + "-" + variant + "-" + impl + ".png");
                const std::string command = std::string("\"") + LIGHTLAB_EXECUTABLE + "\" render \"" + file + "\"" +
                                            " --size 64x64 --impl " + impl +
                                            (variant.empty() ? "" : " --variant " + variant) + " -o \"" + png.string() +
                                            "\" >/dev/null 2>&1";
                INFO(command);
                CHECK(std::system(command.c_str()) == 0);
                CHECK(std::filesystem::file_size(png) > 100);
            }
    }
}
#endif
