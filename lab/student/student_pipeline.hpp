#pragma once
// The model evaluated with the student's functions (student_pipeline.cpp), shared by the image
// (renderWithStudent), the inspector (compareAtPoint) and shadeWithStudent.
#include <vector>

#include "exercise_bridge.hpp"
#include "lightlab/scene.hpp"
#include "student_spectral.hpp"

namespace lightlab::student {

/// Per light, decided once per scene: can the exercise replace core for it? ex09 only for a bilinear
/// table that keeps the exercise's contract, ex13 only for a stratified rectangle, with the jitter read
/// back from core's own sample points (checked by comparing the exercise's contract with core at two
/// probe points; other shapes and estimators stay core's).
struct LightPlan {
    bool tableExercise = false;      ///< goniometric: use ex09
    exercise::IntensityTable table;  ///< the light's table in float, for ex09
    bool areaExercise = false;       ///< area: use ex13
    int areaStrata = 1;              ///< k of its k × k strata
    std::vector<float> areaJitter;   ///< core's own sample pattern, 2 k² numbers (ex13's jitter)
};
std::vector<LightPlan> planLights(const Scene&);

/// Where compareAtPoint collects its rows (null while rendering).
struct Trace {
    std::vector<ComparedValue>* values = nullptr;
    const ShadeResult* reference = nullptr;
};

/// For a scene with spectra pass its SpectralPlan, the plan's geometric twin as the scene, the twin's
/// material at the point and the point's object (student_spectral.hpp).
StudentShade evaluateWithStudent(const Scene&, const std::vector<LightPlan>&, const SurfacePointT<double>&, IssueLog&,
                                 Trace* trace = nullptr, const SpectralPlan* spectral = nullptr, int object = -1);

}  // namespace lightlab::student
