// Whole scenes at the edges (docs/numerics.md, "Edge cases: scenes"): no lights, 10,000 lights, a camera
// inside a sphere or a box, coordinates at the file's limits, and the most extreme scene a file allows,
// rendered: every pixel finite, every displayed value in [0, 1].
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "lightlab/display.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "stress_support.hpp"

using namespace stress;

namespace {

/// Every covered pixel of the explained double render finite, and its displayed colour in [0, 1].
void requireFiniteRender(const Scene& scene, int width, int height) {
    const HitBuffer hits = traceHitBuffer(scene, width, height);
    for (Term term : {Term::Ambient, Term::Diffuse, Term::Specular, Term::Total}) {
        const RenderedImage image = renderImage(scene, hits, term, ShadingImpl::Explained);
        for (std::size_t i = 0; i < image.linear.size(); ++i) {
            INFO("pixel " << i << ", term " << toString(term));
            REQUIRE(isFinite(image.linear[i]));
            const Color shown = applyDisplay(scene.display, image.linear[i]);
            REQUIRE(minChannel(shown) >= 0);
            REQUIRE(maxChannel(shown) <= 1);
        }
    }
    // The float explained path on the same pixels.
    for (const PixelHit& px : hits.pixels) {
        if (!px.hit()) continue;
        const auto r = shadeExplained(scene, SurfacePointT<float>{glm::vec3(px.position), glm::vec3(px.normal),
                                                                  scene.objects[std::size_t(px.object)].material});
        REQUIRE(firstNonFinite(r) == "");
    }
}

std::string manyLightsJson(int count) {
    std::ostringstream out;
    out << R"({"camera": {"position": [0, 0, 8]}, "image": {"width": 8, "height": 8}, "ambient": [0.01, 0.01, 0.01], "lights": [)";
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < count; ++i)
        out << (i ? "," : "") << R"({"type": "point", "position": [)" << u(rng) << ", " << u(rng) << ", " << u(rng)
            << R"(], "intensity": [1e-4, 1e-4, 1e-4]})";
    out << R"(], "objects": [{"shape": "sphere", "material": {"specular": [0.5, 0.5, 0.5]}}]})";
    return out.str();
}

}  // namespace

TEMPLATE_TEST_CASE("a scene with no lights shows the ambient term alone", "[stress][edge][scene]", float, double) {
    using Real = TestType;
    const Scene scene = sceneWith({}, LightingModel::BlinnPhong, {0.25, 0.5, 1});
    const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 1, 0}, material({0.5, 0.5, 0.5})},
                                         Vec3T<Real>(0, 1, 0));
    CHECK(r.lights.empty());
    CHECK(r.total == ColorT<Real>(0.125, 0.25, 0.5));
    CHECK(firstNonFinite(r) == "");
}

TEST_CASE("10,000 lights: superposition holds and float's sum stays within its bound", "[stress][edge][scene][many]") {
    const Scene scene = parseScene(manyLightsJson(10000), "many.json");
    REQUIRE(scene.lights.size() == 10000);
    const Vec3 x(0, 0, 1), n(0, 0, 1), e(0, 0, 1);
    const Material& m = scene.objects[0].material;
    const ShadeResult all = shadeExplainedWithEye(scene, SurfacePointT<double>{x, n, m}, e);
    const ShadeResultF allF =
        shadeExplainedWithEye(scene, SurfacePointT<float>{glm::vec3(x), glm::vec3(n), m}, glm::vec3(e));
    REQUIRE(firstNonFinite(all) == "");
    REQUIRE(firstNonFinite(allF) == "");
    // Superposition (E1: I = Σ_j I_j): the sum of the lights' terms, summed here in long double.
    long double sum = (long double)(all.ambient.r);
    long double magnitude = sum;
    for (const auto& t : all.lights) {
        sum += (long double)(t.diffuse.r) + (long double)(t.specular.r);
        magnitude += std::abs((long double)(t.diffuse.r)) + std::abs((long double)(t.specular.r));
    }
    CHECK(double(std::abs((long double)(all.total.r) - sum)) <= 1e4 * 1.2e-16 * double(magnitude));
    // Float: a sum of N terms has an error of at most about N ε Σ|terms| (and in practice √N ε);
    // measured here: well below 1e-4 relative (docs/numerics.md, "Many lights").
    const double relative = relativeError(allF.total.r, all.total.r);
    CHECK(relative < 1e-4);
    WARN("10,000 lights: float total relative error " << relative);
    // The same scene rendered: finite everywhere.
    requireFiniteRender(scene, 6, 6);
}

TEST_CASE("a camera inside a sphere sees the inner wall, lit by lights inside", "[stress][edge][scene][inside]") {
    const Scene scene = parseScene(R"({
        "camera": {"position": [0, 0, 0], "target": [0, 0, -1], "fov_deg": 90},
        "ambient": [0.1, 0.1, 0.1],
        "lights": [{"type": "point", "name": "inside", "position": [0, 2, 0], "intensity": [1, 1, 1]},
                   {"type": "point", "name": "outside", "position": [0, 0, -50], "intensity": [5, 5, 5]}],
        "objects": [{"name": "room", "shape": "sphere", "center": [0, 0, 0], "radius": 5,
                     "material": {"diffuse": [0.8, 0.8, 0.8], "specular": [0.3, 0.3, 0.3]}}]})",
                                   "inside.json");
    const HitBuffer hits = traceHitBuffer(scene, 16, 16);
    REQUIRE(hits.coveredPixels() == 256);  // every ray hits the wall around the camera
    int litByInside = 0;
    for (const PixelHit& px : hits.pixels) {
        // The normal faces the camera (the inner wall), so n·e > 0 everywhere.
        CHECK(glm::dot(px.normal, scene.camera.position - px.position) > 0);
        const ShadeResult r =
            shadeExplained(scene, SurfacePointT<double>{px.position, px.normal, scene.objects[0].material});
        REQUIRE(firstNonFinite(r) == "");
        if (maxChannel(r.lights[0].diffuse) > 0) ++litByInside;
        // The light outside the sphere is behind the wall as seen from inside: no light through the wall.
        CHECK(r.lights[1].skipped() == SkipReason::LightBehindSurface);
    }
    CHECK(litByInside > 100);  // the lamp inside lights most of the wall the camera sees
    requireFiniteRender(scene, 8, 8);
}

TEST_CASE("a camera inside a box sees the inner walls, facing it", "[stress][edge][scene][inside]") {
    const Scene scene = parseScene(R"({
        "camera": {"position": [0.1, 0.2, 0.3], "target": [1, 1, 1], "fov_deg": 120},
        "lights": [{"type": "point", "position": [-0.5, 0.5, 0], "intensity": [1, 1, 1]}],
        "objects": [{"shape": "box", "center": [0, 0, 0], "size": [4, 3, 5]}]})",
                                   "box.json");
    const HitBuffer hits = traceHitBuffer(scene, 12, 12);
    REQUIRE(hits.coveredPixels() == 144);
    for (const PixelHit& px : hits.pixels) CHECK(glm::dot(px.normal, scene.camera.position - px.position) > 0);
    requireFiniteRender(scene, 8, 8);
}

TEST_CASE("coordinates and colours at the limits a scene file accepts", "[stress][edge][scene][limits]") {
    auto field = [](const std::string& json) -> std::string {
        try {
            parseScene(json, "limits.json");
        } catch (const InputError& e) {
            return e.field();
        }
        return "(accepted)";
    };
    CHECK(field(R"({"lights": [{"type": "point", "position": [1e15, -1e15, 0]}]})") == "(accepted)");
    CHECK(field(R"({"lights": [{"type": "point", "position": [1.0001e15, 0, 0]}]})") == "lights[0].position");
    CHECK(field(R"({"camera": {"position": [0, 0, -2e15]}})") == "camera.position");
    CHECK(field(R"({"objects": [{"shape": "box", "size": [1, 1e16, 1]}]})") == "objects[0].size");
    CHECK(field(R"({"objects": [{"shape": "sphere", "material": {"diffuse": [1e31, 0, 0]}}]})") ==
          "objects[0].material.diffuse");
    // The message names the file, the field and the value, and says what is allowed.
    try {
        parseScene(R"({"lights": [{"type": "directional", "direction": [0, 0, 3e20]}]})", "limits.json");
        FAIL("accepted a component beyond 1e15");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              "limits.json: lights[0].direction: [0, 0, 3e+20] has a component beyond 1e15, "
              "expected components within [-1e15, 1e15]");
    }
}

TEST_CASE("the most extreme scene a file allows renders without NaN or Inf", "[stress][edge][scene][extreme]") {
    // Everything at its limit at once: lights on the surface with kc = 0 (1/d² → the 1e30 cap),
    // intensities 1e30, shininess 1e9, a spot exponent 1e9 and a 1e-9° cone, a sphere of radius 1e15
    // far away, a grazing camera.
    const Scene scene = parseScene(R"({
        "camera": {"position": [0, 0.001, 8], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 179},
        "display": "preserve-hue",
        "ambient": [1e30, 0, 1e30],
        "lights": [
          {"type": "point", "position": [0, 0, 1], "intensity": [1e30, 1e30, 1e30], "attenuation": [0, 0, 1]},
          {"type": "point", "position": [0, 1, 0], "intensity": [1e30, 0, 1e-30], "attenuation": [0, 1e-30, 0]},
          {"type": "spot", "position": [0, 0, 3], "axis": [0, 0, -1], "cutoff_deg": 1e-9, "exponent": 1e9,
           "intensity": [1e30, 1e30, 1e30], "attenuation": [0, 0, 1e15]},
          {"type": "spot", "position": [1e15, 1e15, 1e15], "axis": [-1, -1, -1], "cutoff_deg": 180, "exponent": 0,
           "intensity": [1e30, 1e30, 1e30]},
          {"type": "directional", "direction": [1e-11, 0, 0], "intensity": [1e30, 1e30, 1e30]}
        ],
        "objects": [
          {"shape": "sphere", "center": [0, 0, 0], "radius": 1,
           "material": {"diffuse": [1e30, 0, 1], "specular": [1e30, 1e30, 0], "shininess": 1e9}},
          {"shape": "plane", "point": [0, -1, 0], "normal": [0, 1e-11, 0],
           "material": {"diffuse": [0, 0, 0], "specular": [1, 1, 1], "shininess": 0}},
          {"shape": "sphere", "center": [0, 0, -1e15], "radius": 1e15,
           "material": {"diffuse": [1, 1, 1], "specular": [1, 1, 1], "shininess": 1e-9}}
        ]})",
                                   "extreme.json");
    requireFiniteRender(scene, 24, 24);
}
