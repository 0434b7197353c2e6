#pragma once
/// \file shading_plan.hpp
/// The shading plan: made once per frame from the scene, it decides what each pixel needs and skips
/// the rest (DESIGN section 2, "specialised per scene"). Every skip is exact -- it leaves out work
/// whose result is known to be zero or constant -- except those the Approximations ask for.
#include <string>
#include <vector>

#include "lightlab/fast/fast_options.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::fast {

/// How the fast path evaluates one light.
enum class LightPath {
    Skipped,            ///< delivers nothing anywhere: switched off, or intensity 0
    DirectionalConstH,  ///< l and e fixed: n·h with h computed once per frame (lecture: "h konstant")
    Directional,        ///< l fixed, e per pixel
    Point,              ///< l, distance and attenuation per pixel
    Spot,               ///< a point light plus the cone test and cos^n α
    Scalar,             ///< core's scalar explained code, per pixel (goniometric and area lights,
                        ///< spots with a cone too narrow for float)
};
std::string_view toString(LightPath);

/// How x^p is evaluated for one exponent.
struct PowerPlan {
    enum class Kind {
        One,         ///< p = 0: the factor is 1 (0^0 = 1)
        Integer,     ///< repeated squaring, exact in float
        General,     ///< exp(p · log x), accurate to a few float ulps
        Polynomial,  ///< exp2(p · log2 x) with short polynomials (Approximations::polynomialPow)
        Schlick,     ///< x / (n − n x + x) (Approximations::schlickSpecular)
    };
    Kind kind = Kind::One;
    double exponent = 0;
};

struct LightPlan {
    int lightIndex = 0;
    LightPath path = LightPath::Skipped;
    PowerPlan spotPower;            ///< Spot only
    bool attenuated = false;        ///< attenuation other than [1, 0, 0]
    Vec3 constantH{0, 0, 1};        ///< DirectionalConstH: h = (l + e) / |l + e|
};

/// What one object (material) needs.
struct MaterialPlan {
    bool specular = false;          ///< false when r_s = 0, the model is Lambert, or the term shown has none
    PowerPlan specularPower;        ///< for Blinn-Phong: of (n·h)² with exponent q/2 (see shading_plan.cpp)
    bool scalarOnly = false;        ///< an exponent too large for float (> kMaxFloatExponent): core's scalar code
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
    bool ambient = false;           ///< false when I_a = 0 or the term shown has none
    bool diffuse = true;            ///< false for the ambient and specular term images
    bool anySpecular = false;
    bool viewerAtInfinity = false;  ///< e fixed (infinite viewer, or Approximations::constantEye)
    Vec3 fixedEye{0, 0, 1};         ///< e when viewerAtInfinity
    bool cullTiles = true;
    bool general = false;           ///< made with options.planSkips = false (no skips at all)
    std::vector<LightPlan> lights;  ///< one per scene light, in file order
    std::vector<MaterialPlan> materials;  ///< one per scene object

    int count(LightPath) const;
    /// One line per decision, for the lab and `lightlab bench`: "specular skipped for 'floor': r_s = 0".
    std::vector<std::string> describe(const Scene&) const;
};

/// Make the plan for one frame. options.planSkips = false gives the general plan (every term of the
/// model, every light as a spot with a cone test, e per pixel, exp/log powers): the same image, slower.
ShadingPlan makeShadingPlan(const Scene&, Term, const FastOptions&);

}  // namespace lightlab::fast
