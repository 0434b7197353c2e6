#pragma once
// The bridge between core's types (double) and the exercises' (float): which exercises are
// implemented, and calls into the student's code that never let an exception escape.
#include <array>
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <typeinfo>

#include "lightlab/color.hpp"
#include "lightlab/vector_math.hpp"
#include "lightlab_exercise/exercises.hpp"
#include "lightlab_student/student_mode.hpp"

namespace lightlab::student {

/// The exercises in the manifest's order (exercises/manifest.json).
enum class Exercise {
    Lambert,
    AmbientDiffuse,
    Reflection,
    Phong,
    HalfVector,
    BlinnPhong,
    PointLight,
    SpotFactor,
    TableLookup,
    FullModel,
    PreserveHue,
    MatchExponent,
    AreaLight,
    SpectralColour
};
inline constexpr std::size_t kExerciseCount = 14;
inline std::size_t indexOf(Exercise e) { return static_cast<std::size_t>(e); }

bool isImplemented(Exercise);
const std::string& idOf(Exercise);  ///< "ex01"

inline exercise::Vec3 toFloat(const Vec3& v) { return {float(v.x), float(v.y), float(v.z)}; }
inline exercise::Color toFloat(const Color& c) { return {float(c.r), float(c.g), float(c.b)}; }
inline Vec3 toVec3(const exercise::Vec3& v) { return {v.x, v.y, v.z}; }
inline Color toColor(const exercise::Color& c) { return {c.r, c.g, c.b}; }

inline bool finite(float v) { return std::isfinite(v); }
inline bool finite(const exercise::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const exercise::SurfaceXyz& s) { return std::isfinite(s.lightY) && finite(s.xyz); }
inline bool finite(const exercise::PointLightIncident& in) {
    return finite(in.l) && std::isfinite(in.distance) && std::isfinite(in.attenuation) && finite(in.delivered);
}

/// What went wrong in the student's functions, counted per exercise (thread-safe: renders run on
/// all cores).
class IssueLog {
public:
    void threw(Exercise, const std::string& what);
    void notFinite(Exercise);
    void nonFinitePixel();
    StudentIssues summary() const;

private:
    mutable std::mutex mutex_;
    std::array<std::size_t, kExerciseCount> threw_{}, notFinite_{};
    std::array<std::string, kExerciseCount> firstMessage_;
    std::size_t nonFinitePixels_ = 0;
};

/// Calls the student's function; nothing when the exercise is not implemented or it threw (then
/// core's value is used). A NaN or infinite result is returned, and logged: it is the student's answer.
template <class F> auto attempt(Exercise exercise, IssueLog& log, F&& call) -> std::optional<decltype(call())> {
    if (!isImplemented(exercise)) return std::nullopt;
    try {
        auto value = call();
        if (!finite(value)) log.notFinite(exercise);
        return value;
    } catch (const exercise::NotImplemented&) {
        return std::nullopt;  // implemented for other inputs only: core's value here
    } catch (const std::exception& e) {
        log.threw(exercise, std::string(typeid(e).name()) + ": " + e.what());
    } catch (...) {
        log.threw(exercise, "an exception that is not a std::exception");
    }
    return std::nullopt;
}

}  // namespace lightlab::student
