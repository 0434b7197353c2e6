// Student mode (lab/student/) with three sets of exercise files, one test program each:
//   solutions  every value equals core's at every pixel of every preset; the difference image is dark
//   stubs      every exercise missing, every value core's own, nothing differs
//   wrong ex04 (solutions, with Phong specular from a light behind the surface) the first value that
//              differs is that light's specular term
// kLightlabStudentSet names the set this program was linked with (a one-line file per set that
// tests/grading/CMakeLists.txt writes, so that this file is compiled once for all three).
#include <catch2/catch.hpp>

#include <string>

#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab_student/student_mode.hpp"

extern const char* const kLightlabStudentSet;

using namespace lightlab;

namespace {

const std::string kSet = kLightlabStudentSet;

/// The preset scenes, each traced at a small size.
struct TracedPreset {
    std::string name;
    Scene scene;
    HitBuffer hits;
};

const std::vector<TracedPreset>& presets() {
    static const std::vector<TracedPreset> all = [] {
        std::vector<TracedPreset> v;
        for (const PresetInfo& p : listPresets()) {
            Scene scene = loadScene(p.path);
            HitBuffer hits = traceHitBuffer(scene, 48, 48);
            v.push_back({p.name, std::move(scene), std::move(hits)});
        }
        return v;
    }();
    return all;
}

}  // namespace

TEST_CASE("the presets are there to test with", "[student]") { REQUIRE(presets().size() >= 5); }

TEST_CASE("student mode agrees with core value by value at every pixel", "[student]") {
    if (kSet == "wrong-ex04") return;  // the wrong set differs by design: see below
    for (const TracedPreset& p : presets()) {
        int compared = 0;
        for (int y = 0; y < p.hits.height; y += 3)
            for (int x = 0; x < p.hits.width; x += 3) {
                const auto c = student::compareAtPixel(p.scene, p.hits, x, y);
                if (!c) continue;
                ++compared;
                INFO(p.name << " pixel " << x << "," << y);
                if (c->firstDifference >= 0) {
                    const student::ComparedValue& v = c->values[std::size_t(c->firstDifference)];
                    INFO(v.label << ": student (" << v.student[0] << ", " << v.student[1] << ", " << v.student[2]
                                 << "), core (" << v.reference[0] << ", " << v.reference[1] << ", " << v.reference[2]
                                 << ") " << v.note);
                    CHECK(c->firstDifference == -1);
                }
                CHECK(c->issues.lines.empty());
                for (const student::ComparedValue& v : c->values) {
                    // A light an exercise does not cover (a disk, a closed form) keeps core's value.
                    const bool notCovered = v.note.find("does not cover") != std::string::npos;
                    INFO(v.label << ": " << v.note);
                    CHECK(v.implemented == (kSet == "solutions" && !notCovered));
                }
            }
        CHECK(compared > 0);
    }
}

TEST_CASE("the difference image of student mode", "[student]") {
    for (const TracedPreset& p : presets()) {
        const student::HeatMap map = student::renderDifferenceHeatMap(p.scene, p.hits);
        INFO(p.name << ": max difference " << map.maxDifference);
        CHECK(map.width == p.hits.width);
        CHECK(map.rgba8.size() == p.hits.pixels.size() * 4);
        CHECK(map.nonFinitePixels == 0);
        if (kSet == "stubs") CHECK(map.maxDifference < 1e-12);     // core's values, summed in another order
        if (kSet == "solutions") CHECK(map.maxDifference < 1e-3);  // float against double
    }
}

TEST_CASE("which exercises student mode reports missing", "[student]") {
    const auto missing = student::missingExercises();
    if (kSet == "stubs") {
        CHECK(missing.size() == 13);
        CHECK(student::missingExercisesBanner().find("ex04 Phong specular") != std::string::npos);
    } else {
        CHECK(missing.empty());
        CHECK(student::missingExercisesBanner().empty());
    }
}

TEST_CASE("a wrong exercise is found where it first departs from core", "[student]") {
    if (kSet != "wrong-ex04") return;
    // A Phong scene, a light behind the surface, the eye near its mirror direction: the wrong ex04
    // gives specular there.
    Scene scene;
    scene.model = LightingModel::Phong;
    scene.camera.position = {-3, 0, 2};
    scene.camera.target = {0, 0, 0};
    DirectionalLight behind;
    behind.direction = glm::normalize(Vec3(0.8, 0, -0.2));
    scene.lights.push_back({"behind", behind, true, {}});
    SurfacePointT<double> point;
    point.n = {0, 0, 1};
    point.material.specular = {1, 1, 1};
    point.material.shininess = 2;
    const student::PointComparison c = student::compareAtPoint(scene, point);
    REQUIRE(c.firstDifference >= 0);
    const student::ComparedValue& v = c.values[std::size_t(c.firstDifference)];
    CHECK(v.quantity == "specular");
    CHECK(v.exercise == "ex04");
    CHECK(v.lightIndex == 0);
    const std::string json = student::comparisonJson(c);
    CHECK(json.find("\"first_difference\": \"lights[0] 'behind': specular\"") != std::string::npos);
}

TEST_CASE("heat map colours rise with the difference", "[student]") {
    CHECK(student::heatColor(0) == std::array<std::uint8_t, 3>{0, 0, 0});
    CHECK(student::heatColor(10) == std::array<std::uint8_t, 3>{255, 255, 255});
    const auto nan = student::heatColor(std::nan(""));
    CHECK(nan == std::array<std::uint8_t, 3>{255, 0, 255});
    int previous = -1;
    for (double d = 1e-5; d <= 1; d *= 10) {
        const auto c = student::heatColor(d);
        const int brightness = c[0] + c[1] + c[2];
        CHECK(brightness > previous);
        previous = brightness;
    }
}
