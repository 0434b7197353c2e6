#pragma once
/// \file shading_plan.hpp
/// The shading plan: made once per frame from the scene, it decides what each pixel needs and skips
/// the rest (docs/performance.md, "The plan's skips"). Every skip is exact -- it leaves out work
/// whose result is known to be zero or constant -- except those the Approximations ask for.
#include <string>
#include <vector>

#include "lightlab/fast/fast_options.hpp"
#include "lightlab/fast/shading_choices.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::fast {

std::string_view toString(LightPath);

/// How x^p is evaluated for one exponent.
struct PowerPlan {
    PowerMethod method = PowerMethod::One;
    double exponent = 0;
};

struct LightPlan {
    int lightIndex = 0;
    LightPath path = LightPath::Skipped;
    PowerPlan spotPower;      ///< Spot only
    bool attenuated = false;  ///< attenuation other than [1, 0, 0]
    Vec3 constantH{0, 0, 1};  ///< DirectionalConstH: h = (l + e) / |l + e|
};

/// What one object (material) needs.
struct MaterialPlan {
    bool specular = false;    ///< false when r_s = 0, the model is Lambert, or the term shown has none
    PowerPlan specularPower;  ///< for Blinn-Phong: of (n·h)² with exponent q/2 (see shading_plan.cpp)
    bool scalarOnly = false;  ///< an exponent too large for float (> kMaxFloatExponent): core's scalar code
};

/// Exponents above this go to core's scalar code: float's 24 bits give x^p a relative error of about
/// p · 3e-7, 0.12 % at 4096 (a third of one 8-bit level at white).
inline constexpr double kMaxFloatExponent = 4096;
/// Spot cones narrower than this go to core's scalar code: float cannot resolve 1 − cos Θ below ~1e-4.
inline constexpr double kMinFloatCutoffDeg = 1.0;

struct ShadingPlan {
    Term term = Term::Total;
    LightingModel model = LightingModel::BlinnPhong;
    Approximations approx;
    bool ambient = false;  ///< false when I_a = 0 or the term shown has none
    bool diffuse = true;   ///< false for the ambient and specular term images
    bool anySpecular = false;
    bool viewerAtInfinity = false;  ///< e fixed (infinite viewer, or Approximations::constantEye)
    Vec3 fixedEye{0, 0, 1};         ///< e when viewerAtInfinity
    bool cullTiles = true;
    bool general = false;                 ///< made with options.planSkips = false (no skips at all)
    std::vector<LightPlan> lights;        ///< one per scene light, in file order
    std::vector<MaterialPlan> materials;  ///< one per scene object

    int count(LightPath) const;
    /// One line per decision, for the lab and `lightlab bench`: "specular skipped for 'floor': r_s = 0".
    std::vector<std::string> describe(const Scene&) const;
};

/// Make the plan for one frame. options.planSkips = false gives the general plan (every term of the
/// model, every light as a spot with a cone test, e per pixel, exp/log powers): the same image, slower.
ShadingPlan makeShadingPlan(const Scene&, Term, const FastOptions&);

}  // namespace lightlab::fast
