// Which exercises are implemented: each is called once on a simple, valid input; a stub throws
// NotImplemented there. The answers are kept for the program's lifetime.
#include "exercise_bridge.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace lightlab::student {

namespace {

struct ManifestEntry {
    const char* id;
    const char* title;
    const char* file;
};
constexpr ManifestEntry kManifest[] = {
#include "student_manifest.inc"
};
static_assert(sizeof kManifest / sizeof kManifest[0] == kExerciseCount,
              "exercises/manifest.json and exercise_bridge.hpp list different exercises");

/// Calls the exercise on a simple input: false if it throws NotImplemented.
bool probe(Exercise e) {
    namespace ex = lightlab::exercise;
    const ex::Vec3 up(0, 0, 1), down(0, 0, -1);
    const ex::Color white(1.0f);
    try {
        switch (e) {
            case Exercise::Lambert: ex::lambertDiffuse(up, up, white, white); break;
            case Exercise::AmbientDiffuse: ex::ambientPlusDiffuse(up, up, white, white, white); break;
            case Exercise::Reflection: ex::reflectionVector(up, up); break;
            case Exercise::Phong: ex::phongSpecular(up, up, up, white, white, 10); break;
            case Exercise::HalfVector: ex::halfVector(up, up, up); break;
            case Exercise::BlinnPhong: ex::blinnPhongSpecular(up, up, up, white, white, 10); break;
            case Exercise::PointLight: ex::pointLightIncident(up, white, ex::Attenuation{}, ex::Vec3(0.0f)); break;
            case Exercise::SpotFactor: ex::spotFactor(down, up, 30, 1); break;
            case Exercise::TableLookup: {
                ex::IntensityTable table;
                table.thetaDeg = {0, 90};
                table.phiDeg = {0};
                table.values = {1, 0};
                ex::tableLookup(table, 45, 0);
                break;
            }
            case Exercise::FullModel: ex::shadeAllLights(up, up, ex::Material{}, ex::Model::Phong, white, {}); break;
            case Exercise::PreserveHue: ex::displayPreserveHue(ex::Color(0.5f)); break;
            case Exercise::MatchExponent: ex::blinnPhongExponentMatchingPhong(10); break;
            case Exercise::AreaLight: {
                ex::RectangleLight light;
                light.center = up;
                light.edgeV = ex::Vec3(0, -1, 0);  // the front faces down, toward the origin
                ex::areaLightDiffuse(light, 1, {0.5f, 0.5f}, ex::Vec3(0.0f), up, white);
                break;
            }
            case Exercise::SpectralColour: {
                // Either of its two functions counts: each falls back to core where it throws.
                bool any = false;
                try {
                    ex::spectrumToXyz({1, 1}, {1, 1}, ex::ColourMatching{{1, 1}, {1, 1}, {1, 1}}, 5);
                    any = true;
                } catch (const ex::NotImplemented&) {
                }
                if (!any) ex::xyzToLinearSrgb(ex::Vec3(95.047f, 100.0f, 108.883f));
                break;
            }
        }
    } catch (const ex::NotImplemented&) {
        return false;
    } catch (...) {
        return true;  // implemented, but not happy with this input: its errors show where it is used
    }
    return true;
}

}  // namespace

const std::vector<ExerciseStatus>& exerciseStatus() {
    static const std::vector<ExerciseStatus> status = [] {
        std::vector<ExerciseStatus> all;
        for (std::size_t i = 0; i < kExerciseCount; ++i)
            all.push_back({kManifest[i].id, kManifest[i].title, kManifest[i].file, probe(static_cast<Exercise>(i))});
        return all;
    }();
    return status;
}

bool isImplemented(Exercise e) { return exerciseStatus()[indexOf(e)].implemented; }
const std::string& idOf(Exercise e) { return exerciseStatus()[indexOf(e)].id; }

std::vector<std::string> missingExercises() {
    std::vector<std::string> ids;
    for (const ExerciseStatus& s : exerciseStatus())
        if (!s.implemented) ids.push_back(s.id);
    return ids;
}

std::string missingExercisesBanner() {
    std::string list;
    for (const ExerciseStatus& s : exerciseStatus())
        if (!s.implemented) list += (list.empty() ? "" : ", ") + s.id + " " + s.title;
    if (list.empty()) return "";
    return "Student mode: not implemented yet, core's reference used instead: " + list;
}

void IssueLog::threw(Exercise e, const std::string& what) {
    std::lock_guard lock(mutex_);
    if (threw_[indexOf(e)]++ == 0) {
        // typeid names are mangled: show "std::runtime_error", not "St13runtime_error".
        const std::size_t colon = what.find(':');
        std::string type = what.substr(0, colon);
        int status = 0;
        std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.c_str(), nullptr, nullptr, &status),
                                                    std::free);
        if (status == 0 && name) type = name.get();
        firstMessage_[indexOf(e)] = type + (colon == std::string::npos ? "" : what.substr(colon));
    }
}

void IssueLog::notFinite(Exercise e) {
    std::lock_guard lock(mutex_);
    ++notFinite_[indexOf(e)];
}

void IssueLog::nonFinitePixel() {
    std::lock_guard lock(mutex_);
    ++nonFinitePixels_;
}

StudentIssues IssueLog::summary() const {
    std::lock_guard lock(mutex_);
    StudentIssues issues;
    for (std::size_t i = 0; i < kExerciseCount; ++i) {
        const std::string& id = exerciseStatus()[i].id;
        if (threw_[i] > 0)
            issues.lines.push_back(id + " threw " + firstMessage_[i] + " (" + std::to_string(threw_[i]) +
                                   " time(s); core's value was used there)");
        if (notFinite_[i] > 0)
            issues.lines.push_back(id + " returned NaN or infinity " + std::to_string(notFinite_[i]) + " time(s)");
    }
    issues.nonFinitePixels = nonFinitePixels_;
    if (nonFinitePixels_ > 0)
        issues.lines.push_back(std::to_string(nonFinitePixels_) + " pixel(s) are NaN or infinite: shown magenta");
    return issues;
}

}  // namespace lightlab::student
