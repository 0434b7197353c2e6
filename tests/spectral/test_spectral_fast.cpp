// The fast path on a scene with spectra (E34): the per-frame integrated colours shaded in RGB agree
// with the explained path's sums per wavelength within one 8-bit level.
#include <cstdlib>
#include <filesystem>

#include "lightlab/fast/fast_renderer.hpp"
#include "spectral_scene_helpers.hpp"
#include "spectral_test_helpers.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {

/// The largest difference of an 8-bit channel between the two paths' images, and how many pixels differ.
struct Difference {
    int largest = 0;
    std::size_t pixels = 0;
};

Difference compare(const Scene& scene, int size, Term term) {
    const HitBuffer hits = traceHitBuffer(scene, size, size);
    std::vector<Color> explained, fast;
    shadeBufferExplained(scene, hits, term, explained);
    fast::shadeBufferFast(scene, hits, term, fast);
    const auto a = toRgba8(scene, hits, explained, term), b = toRgba8(scene, hits, fast, term);
    Difference d;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        int most = 0;
        for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a[i + c]) - int(b[i + c])));
        d.largest = std::max(d.largest, most);
        d.pixels += most > 0;
    }
    return d;
}

}  // namespace

TEST_CASE("the fast path: the spectral S1 agrees with the explained path per wavelength within one level", "[fast]") {
    const Scene s1 = loadScene((std::filesystem::path(LIGHTLAB_SOURCE_DIR) / "bench" / "S1-spectral.json").string());
    REQUIRE(isSpectral(s1));
    for (const Term term : {Term::Total, Term::Ambient, Term::Diffuse, Term::Specular}) {
        INFO("term " << toString(term));
        const Difference d = compare(s1, 96, term);
        CHECK(d.largest <= 1);
    }
}

TEST_CASE("the fast path: an area light (core's scalar code in it) and a white balance agree too", "[fast]") {
    // An area light goes to core's scalar code inside the fast path (addScalarLights), with the
    // palette's colours; a white balance changes every colour.
    const Scene s = parseScene(R"({"model": "phong", "camera": {"position": [0, 0, 8]}, "ambient": [0.02, 0.02, 0.02],
      "spectral": {"band_nm": 5, "white_balance": "bradford", "adapted_to": "A"},
      "lights": [{"type": "area", "shape": "disk", "center": [0, 2, 3], "normal": [0, -2, -3], "radius": 0.5,
                  "radiance": [2, 2, 2], "samples": 4, "spectrum": "A"},
                 {"type": "point", "position": [-2, 0, 2], "spectrum": "F11"}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS07", "specular_spectrum": "TCS13", "shininess": 20}}]})",
                               "s.json");
    const Difference d = compare(s, 64, Term::Total);
    CHECK(d.largest <= 1);
}

TEST_CASE("the fast path: one renderer over changing spectra gives what a fresh renderer gives, frame by frame",
          "[fast]") {
    // The renderer keeps a frame's integrated colours while their inputs stay the same; every change
    // of a spectrum, a colour, the band width or the white balance must integrate them again.
    Scene s = parseScene(R"({"model": "blinn-phong", "camera": {"position": [0, 0, 8]}, "ambient": [0.02, 0.02, 0.02],
      "spectral": {"band_nm": 5},
      "lights": [{"type": "point", "position": [2, 2, 3], "intensity": [1, 1, 1], "spectrum": "A"},
                 {"type": "directional", "direction": [-1, 0.5, 1], "intensity": [0.4, 0.4, 0.4], "spectrum": "F11"}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS07", "specular": [0.4, 0.4, 0.4], "shininess": 20}}]})",
                         "s.json");
    const Scene other = parseScene(R"({"lights": [{"type": "point", "position": [0, 3, 3], "spectrum": "D65"}],
      "objects": [{"shape": "sphere", "material": {"diffuse_spectrum": "TCS01"}}],
      "spectral": {"white_balance": "bradford", "adapted_to": "F2"}})",
                                   "other.json");
    const HitBuffer hits = traceHitBuffer(s, 48, 48);
    fast::FastRenderer kept;
    kept.setGeometry(hits);
    auto sameAsFresh = [&](const char* what) {
        INFO(what);
        std::vector<Color> a, b;
        kept.shadeLinear(s, Term::Total, a);
        fast::FastRenderer fresh;
        fresh.setGeometry(hits);
        fresh.shadeLinear(s, Term::Total, b);
        REQUIRE(a.size() == b.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.size(); ++i) differing += !(a[i] == b[i]);
        CHECK(differing == 0);
    };
    sameAsFresh("first frame");
    sameAsFresh("the same scene again");
    s.lights[0].spectrum = other.lights[0].spectrum;
    sameAsFresh("a light's spectrum changed");
    std::get<PointLight>(s.lights[0].source).intensity = Color(3, 3, 3);
    sameAsFresh("a light's intensity changed");
    s.objects[0].material.diffuseSpectrum = other.objects[0].material.diffuseSpectrum;
    sameAsFresh("a reflectance changed");
    s.objects[0].material.specular = Color(0.9, 0.1, 0.1);
    sameAsFresh("a colour without a spectrum changed");
    s.ambient = Color(0.3, 0.3, 0.3);
    sameAsFresh("the ambient light changed");
    s.spectral->band = BandWidth::Nm20;
    sameAsFresh("the band width changed");
    s.spectral->whiteBalance = other.spectral->whiteBalance;
    s.spectral->adaptedTo = other.spectral->adaptedTo;
    sameAsFresh("a white balance set");
}
