#pragma once
/// \file student_session.hpp
/// Student mode (docs/exercises.md, "Student mode"): the 3D view and the term images shade
/// with the student's exercise functions where they are implemented and with core's reference where
/// they are not; the whole image is checked against core (the heat map of |student − reference|, the
/// exceptions and NaNs of the student's code); the inspector compares every vector and term at the
/// inspected pixel. Every number comes from the student library (lightlab_student); the lab only
/// shows them. Built without that library (LIGHTLAB_HAVE_STUDENT undefined), student mode is
/// unavailable and says so.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/state/lab_state.hpp"
#include "app/ui/gpu_texture.hpp"
#include "lightlab/render.hpp"

#ifdef LIGHTLAB_HAVE_STUDENT
#include "lightlab_student/student_mode.hpp"
#endif

namespace lightlab::lab {

struct StudentExercise {
    std::string id, title, file;
    bool implemented = false;
};

/// The last check of a whole image at the scene's resolution (scene.width × scene.height, as
/// `lightlab render`), so its numbers do not depend on the window's size.
struct StudentCheck {
    bool ready = false;  ///< done for the scene as it is now
    Term term = Term::Total;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< the heat map
    std::vector<float> difference;   ///< per pixel, the largest channel of |student − reference|
    double maxDifference = 0;
    double threshold = 1.0 / 255;
    std::size_t differingPixels = 0, nonFinitePixels = 0, coveredPixels = 0;
    std::vector<std::string> issues;  ///< exceptions and NaNs of the student's functions (the library's words)
};

class StudentSession {
public:
    /// Whether this program was built with the student library.
    static bool available();
    /// Called once when the lab starts: the student shader then stays quiet on stderr (the lab shows
    /// what it would print in its banner instead).
    static void attach();

    bool on() const { return on_; }
    /// Turns student mode on or off; false when it is not available.
    bool setOn(bool on);

    /// Every exercise in the lecture's order (probed once by the library).
    const std::vector<StudentExercise>& exercises() const;
    std::vector<const StudentExercise*> missing() const;
    const StudentExercise* find(const std::string& id) const;

    /// The term the heat map shows (ex10 computes the total on its own: a wrong ex01 shows in the
    /// diffuse term's map, not in the total's).
    Term heatTerm = Term::Total;

    /// After the frame's images are rendered: check the whole image again when the scene changed,
    /// once the lab is `still` (the check takes a full student and reference render), or now when
    /// the frame must be `complete` (screenshots, state dumps).
    void update(const LabState&, bool still, bool complete);
    const StudentCheck& check() const { return check_; }
    /// The heat map on the GPU (uploaded here, when drawn: the check itself needs no GL context).
    ui::GpuTexture& heatTexture();

    // Where the UI drew things this frame (window pixels: x, y, w, h; w = 0 when not drawn), for
    // scripts and the state dump; and the banner's state.
    std::array<float, 4> bannerRect{}, heatRect{};
    bool bannerCollapsed = false;

#ifdef LIGHTLAB_HAVE_STUDENT
    /// The student's value of every vector and term next to core's at a pin (nothing for the background).
    std::optional<student::PointComparison> compare(const Scene&, const Pin&) const;
#endif

private:
    struct Keys {
        const Scene* scene = nullptr;
        std::uint64_t geometry = 0, lighting = 0;
        int width = 0, height = 0;
        Term term = Term::Total;
        bool operator==(const Keys&) const = default;
    };
    bool on_ = false;
    Keys checked_{};
    StudentCheck check_;
    std::unique_ptr<ui::GpuTexture> texture_;  // made when first drawn (an sf::Texture needs a display)
    bool textureStale_ = false;
};

}  // namespace lightlab::lab
