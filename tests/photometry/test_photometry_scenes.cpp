// Scene fields of goniometric lights ("ies", inline "table", frame, scale, interpolation, tilt_deg)
// and area lights (shapes, sides, estimators): parsing, round trip and every bad-input message.
#include <filesystem>

#include "lightlab/errors.hpp"
#include "lightlab/photometry/flux.hpp"
#include "lightlab/photometry/ies_file.hpp"
#include "lightlab/photometry/ies_table.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
namespace fs = std::filesystem;

namespace {

/// A scene file with one light (the JSON object text) in `dir`, parsed as if loaded from there.
Scene sceneWithLight(const fs::path& dir, const std::string& light) {
    return parseScene("{\"lights\": [" + light + "]}", (dir / "scene.json").string());
}

std::string errorOfLight(const fs::path& dir, const std::string& light) {
    return lightlab::test::errorOf([&] { sceneWithLight(dir, light); });
}

/// Fills `dir` with the IES files the scene tests name.
void addIesFiles(const fs::path& dir) {
    fs::create_directories(dir / "ies");
    fs::copy_file(lightlab::test::iesPath("ael_asa_roadway_ASA_15M_R2.ies"), dir / "ies" / "road.ies");
    fs::copy_file(lightlab::test::iesPath("mdl_typeB_test_file_format_error.ies"), dir / "ies" / "broken.ies");
    lightlab::test::writeFile(dir / "ies" / "tilted.ies",
                              "IESNA:LM-63-1995\n[TEST] t\n[MANUFAC] m\nTILT=INCLUDE\n1\n2\n0 90\n1 0.5\n"
                              "1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n100 100\n");
}

}  // namespace

TEST_CASE("\"ies\" is read relative to the scene file, with frame, scale and interpolation", "[scene][goniometric]") {
    const lightlab::test::ScratchDir dir("scenes");
    addIesFiles(dir);
    const Scene scene = sceneWithLight(dir, R"({"type": "goniometric", "name": "road", "position": [0, 5, 0],
        "axis": [0, -1, 0], "phi_zero": [0, 0, 1], "intensity": [0.001, 0.001, 0.001], "attenuation": [0, 0, 1],
        "ies": "ies/road.ies", "interpolation": "catmull-rom"})");
    REQUIRE(scene.lights.size() == 1);
    const auto& g = std::get<GoniometricLight>(scene.lights[0].source);
    CHECK(g.iesPath == "ies/road.ies");
    CHECK(g.sourceFile == (dir / "ies" / "road.ies").lexically_normal().string());
    CHECK(g.table.interpolation == TableInterpolation::CatmullRom);
    CHECK(g.table.thetaDeg.size() == 37);
    CHECK(g.table.phiDeg.size() == 145);
    CHECK(g.phiZero.z == Approx(1));
    CHECK(g.intensity.r == 0.001);
    // The table is the file's, in candela: same flux as loading the file directly.
    const GoniometricTable direct = goniometricTableFromIes(
        loadIes(lightlab::test::iesPath("ael_asa_roadway_ASA_15M_R2.ies")), 0, TableInterpolation::CatmullRom);
    CHECK(luminousFlux(g.table) == Approx(luminousFlux(direct)));
    // The light straight below: the C0 vertical 0° value, 1666 cd, × 0.001 / 5².
    const auto in = incidentAt(g, Vec3(0, 0, 0));
    CHECK(in.delivered.r == Approx(1666 * 0.001 / 25));
}

TEST_CASE("tilt_deg scales an IES file with TILT data by its factor at that tilt", "[scene][goniometric][tilt]") {
    const lightlab::test::ScratchDir dir("scenes");
    addIesFiles(dir);
    const Scene scene = sceneWithLight(
        dir, R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/tilted.ies", "tilt_deg": 45})");
    const auto& tilted = std::get<GoniometricLight>(scene.lights[0].source);
    CHECK(tilted.tiltDeg == 45);
    CHECK(tilted.table.sample(0, 0) == Approx(100 * 0.75));  // factor 1 at 0°, 0.5 at 90°: 0.75 at 45°
}

TEST_CASE("bad goniometric fields are errors naming the file, the field and the problem",
          "[scene][goniometric][errors]") {
    const lightlab::test::ScratchDir dir("scenes");
    addIesFiles(dir);
    const std::string scene = (dir / "scene.json").string();
    struct Case {
        const char* light;
        std::vector<std::string> expected;
    };
    const Case cases[] = {
        {R"({"type": "goniometric", "position": [0, 1, 0]})", {"lights[0].table", "missing", "\"ies\""}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/road.ies", "table": {"theta_deg": [0], "phi_deg": [0], "values": [[1]]}})",
         {"lights[0].table", "together with \"ies\""}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/none.ies"})",
         {"lights[0].ies", "\"ies/none.ies\" cannot be used", "no such file"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/broken.ies"})",
         {"lights[0].ies", "broken.ies: line 3: 'file' is not a number"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": ""})", {"lights[0].ies", "not a file name"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": 3})", {"lights[0].ies", "expected a string"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/road.ies", "tilt_deg": 10})",
         {"lights[0].tilt_deg", "TILT=NONE"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/tilted.ies", "tilt_deg": 400})",
         {"lights[0].tilt_deg", "out of range"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/road.ies", "interpolation": "cubic"})",
         {"lights[0].interpolation", "\"cubic\" is not known"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "interpolation": "nearest", "table": {"theta_deg": [0, 90], "phi_deg": [0], "values": [[1, 0]], "interpolation": "nearest"}})",
         {"lights[0].interpolation", "both here and in the table"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "tilt_deg": 5, "table": {"theta_deg": [0, 90], "phi_deg": [0], "values": [[1, 0]]}})",
         {"lights[0].tilt_deg", "with \"ies\""}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "table": {"theta_deg": [0, 90], "phi_deg": [0], "values": [[1, 0]], "system": "D"}})",
         {"lights[0].table.system", "\"D\" is not a photometric system"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "table": {"theta_deg": [-100, 90], "phi_deg": [0, 90], "values": [[1, 0], [1, 0]], "system": "B"}})",
         {"lights[0].table.theta_deg[0]", "out of range", "[-90, 90]"}},
        {R"({"type": "goniometric", "position": [0, 1, 0], "ies": "ies/road.ies", "ies_path": "x"})",
         {"lights[0].ies_path", "unknown field"}},
    };
    for (const Case& c : cases) {
        INFO(c.light);
        const std::string message = errorOfLight(dir, c.light);
        INFO(message);
        CHECK(message.rfind(scene, 0) == 0);
        for (const auto& part : c.expected) CHECK(message.find(part) != std::string::npos);
    }
}

TEST_CASE("area lights: rectangle, disk and polygon with sides and estimators", "[scene][area]") {
    const lightlab::test::ScratchDir dir("area-scenes");
    const Scene scene = parseScene(R"({"lights": [
        {"type": "area", "shape": "rectangle", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1], "estimator": "closed-form"},
        {"type": "area", "shape": "disk", "center": [0, 2, 0], "normal": [0, -2, 0], "radius": 0.25, "two_sided": true,
         "estimator": "solid-angle", "specular_estimator": "uniform", "samples": 32, "radiance": [2, 2, 2]},
        {"type": "area", "shape": "polygon", "vertices": [[0, 2, 0], [0, 2, 1], [1, 2, 1], [1.5, 2, 0.5], [1, 2, 0]]}
    ]})",
                                   (dir / "scene.json").string());
    REQUIRE(scene.lights.size() == 3);
    const auto& rect = std::get<AreaLight>(scene.lights[0].source);
    CHECK(rect.shape == AreaShape::Rectangle);
    CHECK(rect.diffuseEstimator == AreaEstimator::ClosedForm);
    CHECK(rect.specularEstimator == AreaEstimator::Stratified);  // the default
    CHECK(rect.normal().y == Approx(-1));
    const auto& disk = std::get<AreaLight>(scene.lights[1].source);
    CHECK(disk.shape == AreaShape::Disk);
    CHECK(disk.diskNormal.y == Approx(-1));  // normalised
    CHECK(disk.radius == 0.25);
    CHECK(disk.twoSided);
    CHECK(disk.diffuseEstimator == AreaEstimator::SolidAngle);
    CHECK(disk.specularEstimator == AreaEstimator::UniformArea);
    CHECK(disk.samples == 32);
    const auto& poly = std::get<AreaLight>(scene.lights[2].source);
    CHECK(poly.shape == AreaShape::Polygon);
    CHECK(poly.corners().size() == 5);
    CHECK(poly.area() == Approx(1.25));
    CHECK(poly.normal().y == Approx(1));  // counter-clockwise seen from above (+y): the front faces up
    CHECK(poly.center.x == Approx(0.7));
    CHECK(poly.diffuseEstimator == AreaEstimator::Stratified);  // the default
}

TEST_CASE("bad area fields are errors naming the field and the value", "[scene][area][errors]") {
    const lightlab::test::ScratchDir dir("area-errors");
    struct Case {
        const char* light;
        std::vector<std::string> expected;
    };
    const Case cases[] = {
        {R"({"type": "area", "shape": "triangle", "center": [0, 0, 0]})",
         {"lights[0].shape", "\"triangle\"", "\"disk\" or \"polygon\""}},
        {R"({"type": "area", "shape": "disk", "center": [0, 0, 0], "radius": 1})", {"lights[0].normal", "missing"}},
        {R"({"type": "area", "shape": "disk", "center": [0, 0, 0], "normal": [0, 0, 0]})",
         {"lights[0].normal", "no direction"}},
        {R"({"type": "area", "shape": "disk", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 0})",
         {"lights[0].radius", "out of range"}},
        {R"({"type": "area", "shape": "disk", "center": [0, 0, 0], "normal": [0, 1, 0], "u": [1, 0, 0]})",
         {"lights[0].u", "unknown field", "radius"}},
        {R"({"type": "area", "shape": "rectangle", "center": [0, 0, 0], "radius": 2})",
         {"lights[0].radius", "unknown field"}},
        {R"({"type": "area", "shape": "rectangle", "center": [0, 0, 0], "u": [1, 0, 0], "v": [2, 0, 0]})",
         {"lights[0].v", "spans no area"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, 0]]})",
         {"lights[0].vertices", "at least 3 points"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]})",
         {"lights[0].vertices", "span no area"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]]})",
         {"lights[0].vertices[", "off the plane"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [2, 0, 0], [1, 0.2, 0], [2, 2, 0], [0, 2, 0]]})",
         {"lights[0].vertices[2]", "non-convex"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0]]})",
         {"lights[0].vertices[1]", "repeats the next vertex"}},
        {R"({"type": "area", "shape": "polygon", "vertices": [[0, 0, 0], [1, 0, "a"], [0, 1, 0]]})",
         {"lights[0].vertices[1]", "3 finite numbers"}},
        {R"({"type": "area", "shape": "polygon", "center": [0, 0, 0], "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]})",
         {"lights[0].center", "unknown field", "vertices"}},
        {R"({"type": "area", "center": [0, 0, 0], "estimator": "monte-carlo"})",
         {"lights[0].estimator", "\"monte-carlo\"", "\"closed-form\""}},
        {R"({"type": "area", "center": [0, 0, 0], "specular_estimator": "closed-form"})",
         {"lights[0].specular_estimator", "no closed form"}},
        {R"({"type": "area", "center": [0, 0, 0], "samples": 0})", {"lights[0].samples", "from 1 to 65536"}},
        {R"({"type": "area", "center": [0, 0, 0], "two_sided": "yes"})", {"lights[0].two_sided", "true or false"}},
    };
    for (const Case& c : cases) {
        INFO(c.light);
        const std::string message = errorOfLight(dir, c.light);
        INFO(message);
        REQUIRE_FALSE(message.empty());
        for (const auto& part : c.expected) CHECK(message.find(part) != std::string::npos);
    }
}

TEST_CASE("goniometric and area lights survive a save and reload", "[scene][roundtrip]") {
    const lightlab::test::ScratchDir dir("scenes");
    addIesFiles(dir);
    const std::string path = (dir / "scene.json").string();
    const Scene original = parseScene(R"({"lights": [
        {"type": "goniometric", "position": [0, 5, 0], "ies": "ies/road.ies", "interpolation": "nearest", "phi_zero": [0, 0, 1]},
        {"type": "goniometric", "position": [0, 5, 0], "table": {"theta_deg": [-90, 90], "phi_deg": [-90, 90], "values": [[1, 2], [3, 4]], "system": "A"}},
        {"type": "area", "shape": "polygon", "vertices": [[0, 2, 0], [0, 2, 1], [1, 2, 1]], "two_sided": true, "estimator": "uniform"},
        {"type": "area", "shape": "disk", "center": [1, 2, 3], "normal": [0, 0, 1], "radius": 0.5, "specular_estimator": "solid-angle"}
    ]})",
                                      path);
    const Scene copy = parseScene(sceneToJson(original), path);
    REQUIRE(copy.lights.size() == 4);
    const auto& g0 = std::get<GoniometricLight>(original.lights[0].source);
    const auto& g1 = std::get<GoniometricLight>(copy.lights[0].source);
    CHECK(g1.iesPath == g0.iesPath);
    CHECK(g1.table.values == g0.table.values);
    CHECK(g1.table.interpolation == TableInterpolation::Nearest);
    const auto& a0 = std::get<GoniometricLight>(copy.lights[1].source);
    CHECK(a0.table.system == PhotometricSystem::TypeA);
    CHECK(a0.table.values == std::vector<double>{1, 2, 3, 4});
    const auto& p0 = std::get<AreaLight>(original.lights[2].source);
    const auto& p1 = std::get<AreaLight>(copy.lights[2].source);
    CHECK(p1.corners() == p0.corners());
    CHECK(p1.twoSided);
    CHECK(p1.diffuseEstimator == AreaEstimator::UniformArea);
    const auto& d1 = std::get<AreaLight>(copy.lights[3].source);
    CHECK(d1.shape == AreaShape::Disk);
    CHECK(d1.radius == 0.5);
    CHECK(d1.specularEstimator == AreaEstimator::SolidAngle);
}

TEST_CASE("the photometry presets load, and their IES files are the ones in data/ies", "[scene][presets]") {
    int found = 0;
    for (const auto& entry : fs::directory_iterator(std::string(LIGHTLAB_SOURCE_DIR) + "/scenes")) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("5", 0) != 0 || entry.path().extension() != ".json") continue;
        INFO(name);
        const Scene scene = loadScene(entry.path().string());
        ++found;
        for (const auto& light : scene.lights)
            if (const auto* g = std::get_if<GoniometricLight>(&light.source); g && !g->iesPath.empty())
                CHECK(fs::exists(g->sourceFile));
    }
    CHECK(found >= 2);
}
