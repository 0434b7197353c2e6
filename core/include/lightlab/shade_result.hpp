#pragma once
/// \file shade_result.hpp
/// Everything the explained path computes for one surface point: every vector, every dot product,
/// every term, and why a term was skipped. The lab's inspector, the step-through, `lightlab shade`
/// and the graders read this.
#include <vector>

#include "lightlab/color.hpp"
#include "lightlab/lighting_model.hpp"
#include "lightlab/skip_reason.hpp"
#include "lightlab/vector_math.hpp"

namespace lightlab {

/// One light's share of the result (the j-th summand of E16).
template <class Real> struct LightTermsT {
    int lightIndex = 0;       ///< index into Scene::lights
    Vec3T<Real> l{0, 0, 1};   ///< unit, toward the light (area lights: toward the centre)
    Vec3T<Real> r{0, 0, 1};   ///< r = 2 (n·l) n − l
    Vec3T<Real> h{0, 0, 1};   ///< h = (l + e) / |l + e|
    Real distance = 0;        ///< to the light; ∞ for a directional light
    Real nDotL = 0;           ///< raw cosine n·l (negative: light behind the surface)
    Real rDotE = 0;           ///< raw cosine r·e
    Real nDotH = 0;           ///< raw cosine n·h
    Real lambert = 0;         ///< max(0, n·l)
    Real specularBase = 0;    ///< max(0, r·e) (Phong) or max(0, n·h) (Blinn-Phong)
    Real specularFactor = 0;  ///< [n·l > 0] · specularBase^p (or ^q)
    Real attenuation = 1;     ///< 1 / (kc + kl d + kq d²)
    Real spot = 1;            ///< spot cos^n α (or 0 outside the cone); goniometric table value; else 1
    Real cosAlpha = 1;        ///< spot / goniometric: cosine to the light's axis
    ColorT<Real> delivered;   ///< f_j = I · attenuation · spot (area: the sum over its samples)
    ColorT<Real> diffuse;     ///< f_j ∘ r_d · max(0, n·l)
    ColorT<Real> specular;    ///< f_j ∘ r_s · specularFactor
    SkipReason skippedDiffuse = SkipReason::None;
    SkipReason skippedSpecular = SkipReason::None;
    int samples = 1;  ///< area lights: how many samples were summed

    /// The main reason this light adds less than it could: the first skip of diffuse, else of specular.
    SkipReason skipped() const { return skippedDiffuse != SkipReason::None ? skippedDiffuse : skippedSpecular; }
};

template <class Real> struct ShadeResultT {
    Vec3T<Real> x{0, 0, 0};  ///< the surface point
    Vec3T<Real> n{0, 0, 1};  ///< unit normal
    Vec3T<Real> e{0, 0, 1};  ///< unit, toward the eye
    Real nDotE = 1;          ///< raw; negative: the viewer sees the back of the surface
    LightingModel model = LightingModel::BlinnPhong;
    DisplayMode displayMode = DisplayMode::Clamp;
    ColorT<Real> ambient;  ///< r_d ∘ I_a
    std::vector<LightTermsT<Real>> lights;
    ColorT<Real> diffuseSum;   ///< Σ_j diffuse_j
    ColorT<Real> specularSum;  ///< Σ_j specular_j
    ColorT<Real> total;        ///< ambient + Σ_j (diffuse_j + specular_j), before the display step
    ColorT<Real> displayed;    ///< after the display step
};

using ShadeResult = ShadeResultT<double>;  ///< the accuracy reference
using ShadeResultF = ShadeResultT<float>;

}  // namespace lightlab
