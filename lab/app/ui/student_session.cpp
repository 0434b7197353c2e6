#include "app/ui/student_session.hpp"

#include "app/views/inspection.hpp"

namespace lightlab::lab {

bool StudentSession::available() {
#ifdef LIGHTLAB_HAVE_STUDENT
    return true;
#else
    return false;
#endif
}

void StudentSession::attach() {
#ifdef LIGHTLAB_HAVE_STUDENT
    // main.cpp registered the shader for `render --impl student`, which prints its banner on every
    // render; the lab renders in bands many times a second and shows the banner itself.
    student::registerStudentShader(false);
#endif
}

bool StudentSession::setOn(bool on) {
    on_ = on && available();
    if (!on_) check_.ready = false;
    return on_ == on;
}

const std::vector<StudentExercise>& StudentSession::exercises() const {
    static const std::vector<StudentExercise> list = [] {
        std::vector<StudentExercise> l;
#ifdef LIGHTLAB_HAVE_STUDENT
        for (const auto& e : student::exerciseStatus()) l.push_back({e.id, e.title, e.file, e.implemented});
#endif
        return l;
    }();
    return list;
}

std::vector<const StudentExercise*> StudentSession::missing() const {
    std::vector<const StudentExercise*> m;
    for (const auto& e : exercises())
        if (!e.implemented) m.push_back(&e);
    return m;
}

const StudentExercise* StudentSession::find(const std::string& id) const {
    for (const auto& e : exercises())
        if (e.id == id) return &e;
    return nullptr;
}

void StudentSession::update(const LabState& st, bool still, bool complete) {
    if (!on_) return;
    const Scene& scene = st.scene;
    const Keys keys{&scene, st.revisions.geometry, st.revisions.lighting, scene.width, scene.height, heatTerm};
    if (keys == checked_ && check_.ready) return;
    check_.ready = false;
    if (!(still || complete)) return;
#ifdef LIGHTLAB_HAVE_STUDENT
    const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
    const student::ImageCheck result = student::checkImage(scene, hits, heatTerm);
    check_.term = heatTerm;
    check_.width = result.heat.width;
    check_.height = result.heat.height;
    check_.rgba = result.heat.rgba8;
    check_.difference = result.heat.difference;
    check_.maxDifference = result.heat.maxDifference;
    check_.threshold = result.heat.threshold;
    check_.differingPixels = result.heat.differingPixels;
    check_.nonFinitePixels = result.heat.nonFinitePixels;
    check_.coveredPixels = hits.coveredPixels();
    check_.issues = result.issues.lines;
    check_.ready = true;
    checked_ = keys;
    textureStale_ = true;
#endif
}

ui::GpuTexture& StudentSession::heatTexture() {
    if (!texture_) texture_ = std::make_unique<ui::GpuTexture>();
    if (textureStale_ && check_.width > 0) texture_->upload(check_.width, check_.height, check_.rgba);
    textureStale_ = false;
    return *texture_;
}

#ifdef LIGHTLAB_HAVE_STUDENT
std::optional<student::PointComparison> StudentSession::compare(const Scene& scene, const Pin& pin) const {
    // The pin's own surface point (it stays fixed when the camera moves), as the inspector's core values.
    const auto point = surfacePointOf(scene, pin);
    if (!point) return std::nullopt;
    return student::compareAtPoint(scene, *point);
}
#endif

}  // namespace lightlab::lab
