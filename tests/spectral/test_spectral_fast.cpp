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
