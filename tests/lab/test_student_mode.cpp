// Student mode's lab side without a display (docs/exercises.md): the option and the script action, the
// session's whole-image check, that a student render request goes through the student's shader,
// and that every quantity the comparison produces has a label and a hint in both languages.
// (This program links this build's exercises/, i.e. the stubs: the student's image is core's.)
#include <catch2/catch.hpp>

#include <set>

#include "app/i18n/i18n.hpp"
#include "app/script/script.hpp"
#include "app/state/lab_options.hpp"
#include "app/ui/student_session.hpp"
#include "app/views/progressive_image.hpp"
#include "lab_test_scenes.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

using namespace lightlab;
using namespace lightlab::lab;

TEST_CASE("the lab option --student and the student_mode script action", "[lab][student]") {
    CHECK(parseLabOptions({"--student"}).student);
    CHECK_FALSE(parseLabOptions({}).student);
    const auto script = parseScript("{\"action\": \"student_mode\", \"on\": true, \"term\": \"diffuse\"}\n", "s.jsonl");
    REQUIRE(script.size() == 1);
    CHECK(script[0].action == "student_mode");
}

#ifdef LIGHTLAB_HAVE_STUDENT
TEST_CASE("the session checks the whole image at the scene's size and with the stubs nothing differs",
          "[lab][student]") {
    StudentSession::attach();
    StudentSession session;
    REQUIRE(StudentSession::available());
    REQUIRE(session.setOn(true));
    CHECK(session.exercises().size() == 14);
    CHECK(session.missing().size() == 14);  // the stubs

    LabState st;
    st.scene = lab_tests::sphereWithSun(LightingModel::Phong);
    st.scene.width = 48;
    st.scene.height = 36;
    session.update(st, false, false);  // moving: no check yet
    CHECK_FALSE(session.check().ready);
    session.update(st, true, false);
    REQUIRE(session.check().ready);
    CHECK(session.check().width == 48);
    CHECK(session.check().height == 36);
    CHECK(session.check().coveredPixels > 0);
    CHECK(session.check().differingPixels == 0);
    CHECK(session.check().maxDifference < 1e-9);
    // A change of the lighting makes it stale until checked again.
    st.revisions.lightingChanged();
    session.update(st, false, false);
    CHECK_FALSE(session.check().ready);
    session.setOn(false);
    CHECK_FALSE(session.on());
}

TEST_CASE("a student request shades through the student's shader and a request without one through core's",
          "[lab][student]") {
    StudentSession::attach();
    const Scene scene = lab_tests::sphereWithSun(LightingModel::BlinnPhong);
    RenderRequest r;
    r.scene = &scene;
    r.width = 32;
    r.height = 24;
    r.geometryKey = r.lightingKey = 1;
    ProgressiveImage preferred, core, student;
    preferred.complete(r);
    CHECK(preferred.impl() == preferredShadingImpl());  // no implementation asked: the lab's usual one
    r.impl = ShadingImpl::Explained;
    core.complete(r);
    r.impl = ShadingImpl::Student;
    CHECK_FALSE(core.matches(r));  // the implementation is part of what an image shows
    student.complete(r);
    CHECK(student.impl() == ShadingImpl::Student);
    CHECK(student.rgba() == core.rgba());  // stubs: core's explained values, so the same 8-bit image
}

TEST_CASE("every quantity of the comparison has a label and a hint in English and German", "[lab][student][i18n]") {
    setenv("LIGHTLAB_SCENES", LIGHTLAB_SOURCE_DIR "/scenes", 1);
    std::set<std::string> quantities;
    for (const auto& preset : listPresets()) {
        const Scene scene = loadScene(preset.path);
        const HitBuffer hits = traceHitBuffer(scene, 40, 30);
        for (int y = 0; y < 30; y += 3)
            for (int x = 0; x < 40; x += 3)
                if (auto c = student::compareAtPixel(scene, hits, x, y))
                    for (const auto& v : c->values) quantities.insert(v.quantity);
    }
    CHECK(quantities.size() >= 10);
    Translator tr;
    for (const auto& q : quantities) {
        INFO(q);
        for (const std::string& key : {"student.q." + q, "student.hint." + q}) {
            CHECK(std::string(tr.in(Lang::En, key)) != key);
            CHECK(std::string(tr.in(Lang::De, key)) != key);
        }
    }
}
#endif
