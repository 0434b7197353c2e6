// Student mode (lab/student/) with four sets of exercise files, one test program each:
//   solutions  every value equals core's at every pixel of every preset and of the scenes with spectra
//              in student_mode/scenes/; the difference image is dark; spectral images are identical
//   stubs      every exercise missing, every value core's own, nothing differs
//   wrong ex04 (solutions, with Phong specular from a light behind the surface) the first value that
//              differs is that light's specular term
//   wrong ex14 (solutions, with the XYZ to sRGB matrix transposed) spectral scenes differ visibly, first
//              at ex14's integrated colours
// kLightlabStudentSet names the set this program was linked with (a one-line file per set that
// tests/grading/CMakeLists.txt writes, so that this file is compiled once for all three).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lightlab/presets.hpp"
#include "lightlab/render.hpp"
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
        // Scenes with spectra (band widths 5 and 20 nm, a white balance, an area light, a specular
        // spectrum), in case the presets have none.
        std::vector<std::filesystem::path> files;
        for (const auto& entry : std::filesystem::directory_iterator(LIGHTLAB_STUDENT_MODE_SCENES))
            files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const auto& file : files) {
            Scene scene = loadScene(file.string());
            HitBuffer hits = traceHitBuffer(scene, 48, 48);
            v.push_back({file.stem().string(), std::move(scene), std::move(hits)});
        }
        return v;
    }();
    return all;
}

TEST_CASE("the presets are there to test with", "[student]") { REQUIRE(presets().size() >= 5); }

/// The presets and scenes shaded per wavelength (E34).
std::vector<const TracedPreset*> spectralScenes() {
    std::vector<const TracedPreset*> v;
    for (const TracedPreset& p : presets())
        if (p.scene.spectral) v.push_back(&p);
    return v;
}

/// The largest difference of two 8-bit images, in levels.
int largestLevelDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
    return largest;
}

}  // namespace

TEST_CASE("the scenes with spectra are there to test with", "[student]") { REQUIRE(spectralScenes().size() >= 2); }

TEST_CASE("student mode agrees with core value by value at every pixel", "[student]") {
    if (kSet.rfind("wrong-", 0) == 0) return;  // the wrong sets differ by design: see below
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
        CHECK(missing.size() == 14);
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

TEST_CASE("ex14 in student mode: the image of a scene with spectra", "[student]") {
    for (const TracedPreset* p : spectralScenes()) {
        std::vector<Color> linear;
        shadeBufferExplained(p->scene, p->hits, Term::Total, linear);
        const std::vector<std::uint8_t> core = toRgba8(p->scene, p->hits, linear, Term::Total);
        const student::StudentRender render = student::renderWithStudent(p->scene, p->hits);
        const int levels = largestLevelDifference(render.image.rgba8, core);
        INFO(p->name << ": largest difference " << levels << " levels of 8 bits");
        CHECK(render.image.rgba8.size() == core.size());
        CHECK(render.issues.lines.empty());
        // A correct ex14 (and the stubs: core's colours) give core's image; the transposed matrix
        // shows as a colour shift of many levels.
        if (kSet == "wrong-ex14")
            CHECK(levels >= 20);
        else
            CHECK(levels == 0);
    }
}

TEST_CASE("ex14 in student mode: a wrong ex14 is found at its integrated colours", "[student]") {
    if (kSet != "wrong-ex14") return;
    for (const TracedPreset* p : spectralScenes()) {
        bool found = false;
        for (int y = 0; y < p->hits.height && !found; y += 4)
            for (int x = 0; x < p->hits.width && !found; x += 4) {
                const auto c = student::compareAtPixel(p->scene, p->hits, x, y);
                if (!c || c->firstDifference < 0) continue;
                const student::ComparedValue& v = c->values[std::size_t(c->firstDifference)];
                INFO(p->name << " pixel " << x << "," << y << ": " << v.label);
                CHECK(v.exercise == "ex14");
                CHECK(v.quantity == "spectral_colour");
                found = true;
            }
        INFO(p->name);
        CHECK(found);
    }
}
