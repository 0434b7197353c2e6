#pragma once
/// \file student_mode.hpp
/// Student mode: the lighting model computed with the student's exercise functions where they are
/// implemented, and with core where they are not (docs/exercises.md, "Student mode").
///
/// - `lightlab render SCENE -o OUT.png --impl student` uses registerStudentShader() (lab/main.cpp).
/// - The lab's inspector shows compareAtPoint(): every vector and term, the student's value next to
///   core's, and the first one that differs.
/// - The lab's difference view shows renderDifferenceHeatMap().
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/shade_explained.hpp"

namespace lightlab::student {

/// One exercise as the lab sees it.
struct ExerciseStatus {
    std::string id;            ///< "ex04"
    std::string title;         ///< "Phong specular"
    std::string file;          ///< "ex04_phong_specular.cpp"
    bool implemented = false;  ///< false while its stub throws NotImplemented: core is used instead
};

/// Every exercise, in the lecture's order. Each is probed once (called on a simple input); the
/// answer is kept for the program's lifetime (the student's code does not change while it runs).
const std::vector<ExerciseStatus>& exerciseStatus();
/// The ids of the exercises not implemented yet.
std::vector<std::string> missingExercises();
/// One line for a banner, e.g. "Student mode: not implemented yet, core's reference used instead:
/// ex04 Phong specular, ex06 Blinn-Phong specular". Empty when every exercise is implemented.
std::string missingExercisesBanner();

/// Register ShadingImpl::Student with core's renderImage (so `--impl student` works). With
/// `printSummary`, each render prints the banner and any exceptions or NaNs of the student's
/// functions to stderr (the command line wants that; the lab shows StudentRender instead).
void registerStudentShader(bool printSummary = true);

/// What the student's functions did during one render or one comparison.
struct StudentIssues {
    std::vector<std::string> lines;  ///< "ex07 threw std::runtime_error: ... (at 1204 points; core's value used there)"
    std::size_t nonFinitePixels = 0;  ///< pixels whose student colour is NaN or infinite (shown magenta)
};

/// The student's colours of one point, term by term (what `--impl student` shows).
struct StudentShade {
    Color ambient, diffuse, specular;
    Color total;      ///< before the display step
    Color displayed;  ///< after it (ex11 for the preserve-hue display)
};
StudentShade shadeWithStudent(const Scene&, const SurfacePointT<double>&);

/// A whole image with the student's functions, and what went wrong in them.
struct StudentRender {
    RenderedImage image;
    StudentIssues issues;
    std::vector<std::string> missing;  ///< exercise ids that fell back to core
};
StudentRender renderWithStudent(const Scene&, const HitBuffer&, Term = Term::Total);

/// One quantity of the model at a point: the student's value next to core's.
struct ComparedValue {
    std::string label;     ///< "lights[1] 'key': r", "ambient", "total", "displayed"
    std::string quantity;  ///< "l", "distance", "attenuation", "spot", "table", "delivered", "r", "h",
                           ///< "diffuse", "specular", "ambient", "total", "displayed"
    std::string exercise;  ///< the exercise that computes it, e.g. "ex03"; empty: core computes it
    int lightIndex = -1;   ///< index into Scene::lights, or -1
    int components = 3;    ///< 1: a scalar (in [0]); 3: a vector or a colour
    std::array<double, 3> student{}, reference{};
    bool implemented = false;  ///< false: the exercise is missing (or failed here): `student` is core's value
    bool differs = false;      ///< beyond float precision (2e-4 relative + 1e-5)
    std::string note;          ///< what went wrong here: "threw ...", "NaN", "not implemented yet"
};

struct PointComparison {
    /// In the order of the model: per light (l, distance, attenuation, spot or table, delivered, r, h,
    /// diffuse, specular), then ambient, total, displayed. Each student value is computed from the
    /// student's own earlier values (as in a student image), so the first difference is the cause.
    std::vector<ComparedValue> values;
    int firstDifference = -1;  ///< index into values of the first value that differs, or -1
    std::vector<std::string> missingExercises;
    StudentIssues issues;
    ShadeResult reference;  ///< core's explained result at the point
};
PointComparison compareAtPoint(const Scene&, const SurfacePointT<double>&);
/// The same for a point of the given object (a scene with spectra needs it for the object's colours;
/// −1: the first object with the point's material).
PointComparison compareAtPoint(const Scene&, const SurfacePointT<double>&, int object);
/// The same for one pixel of a hit buffer; nothing for a background pixel.
std::optional<PointComparison> compareAtPixel(const Scene&, const HitBuffer&, int px, int py);
/// The comparison as JSON (for a headless `shade --impl student`): {"first_difference": label or null,
/// "missing": [ids], "issues": [...], "values": [{"label", "quantity", "exercise", "light", "student",
/// "reference", "implemented", "differs", "note"}]}; scalars as numbers, vectors and colours as arrays.
std::string comparisonJson(const PointComparison&);

/// The difference image: per covered pixel the largest channel of |student − reference| (linear,
/// before the display step), on a logarithmic colour scale.
struct HeatMap {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba8;  ///< row-major RGBA
    std::vector<float> difference;    ///< per pixel the value mapped (0 for the background, NaN where non-finite)
    double maxDifference = 0;         ///< over covered, finite pixels
    std::size_t differingPixels = 0;  ///< with a difference above `threshold`
    std::size_t nonFinitePixels = 0;  ///< the student's colour is NaN or Inf: magenta
    double threshold = 1.0 / 255;     ///< what counts as a visible difference
};
/// black: below 1e-5; then dark blue → purple → orange → yellow at 1e-1 → white at ≥ 1 (one decade
/// per fifth of the scale); NaN magenta; background pixels dark grey.
HeatMap differenceHeatMap(const HitBuffer&, const std::vector<Color>& student, const std::vector<Color>& reference,
                          double threshold = 1.0 / 255);
/// Render with the student's functions and with core's explained path, and map their difference.
HeatMap renderDifferenceHeatMap(const Scene&, const HitBuffer&, Term = Term::Total);
/// The colour of a difference on that scale (for the legend).
std::array<std::uint8_t, 3> heatColor(double difference);

/// One pass over an image for the lab's student mode: the heat map and what the student's functions
/// did (exceptions, NaNs) in one student render plus one reference render (renderWithStudent and
/// renderDifferenceHeatMap would shade the student's image twice).
struct ImageCheck {
    HeatMap heat;
    StudentIssues issues;              ///< NaN pixels are counted here as well as in heat.nonFinitePixels
    std::vector<std::string> missing;  ///< exercise ids that fell back to core
};
ImageCheck checkImage(const Scene&, const HitBuffer&, Term = Term::Total);

}  // namespace lightlab::student
