// The explained path, the local model E16 written to be read next to the lecture:
//   I = r_d ∘ I_a + Σ_j f_j ∘ ( r_d max(0, n·l_j) + r_s · S_j )
//   S_j = [n·l_j > 0] max(0, r_j·e)^p   (Phong)   or   [n·l_j > 0] max(0, n·h_j)^q   (Blinn-Phong)
#include "lightlab/shade_explained.hpp"

#include <stdexcept>

#include "lightlab/display.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/photometry/area_irradiance.hpp"

namespace lightlab {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

/// The geometry and factors of one light's direction l into its record: r (E12), h (E14), the raw
/// cosines, Lambert's factor (E11) and the model's specular factor (E13 or E15). Each is computed here
/// once; the terms are summed from the record (addTerms).
template <class Real>
void evaluateDirection(const Vec3T<Real>& l, const Vec3T<Real>& n, const Vec3T<Real>& e, const Material& material,
                       LightingModel model, LightTermsT<Real>& terms) {
    terms.l = l;
    terms.r = reflectAboutNormal(n, l);
    terms.h = halfVector(l, e, n);
    terms.nDotL = glm::dot(n, l);
    terms.rDotE = glm::dot(terms.r, e);
    terms.nDotH = glm::dot(n, terms.h);
    terms.lambert = lambertFactor(terms.nDotL);
    const Real p = Real(material.shininess);
    // The specular power from the vectors (cosinePower): accurate for large p and q.
    if (model == LightingModel::Phong) {
        terms.specularBase = clampedCosine(terms.rDotE);
        terms.specularFactor = phongSpecularFactor(terms.nDotL, terms.r, e, p);
    } else if (model == LightingModel::BlinnPhong) {
        terms.specularBase = clampedCosine(terms.nDotH);
        terms.specularFactor = blinnPhongSpecularFactor(terms.nDotL, n, terms.h, p);
    }
}

/// The specular skips that do not depend on the light: the Lambert model, a black r_s.
template <class Real>
void classifySpecularSkip(const Material& material, LightingModel model, LightTermsT<Real>& terms) {
    if (terms.skippedSpecular != SkipReason::None) return;
    if (model == LightingModel::Lambert)
        terms.skippedSpecular = SkipReason::LambertModel;
    else if (isBlack(material.specular))
        terms.skippedSpecular = SkipReason::ZeroSpecularColor;
}

/// The j-th summand of E16 from the record: f_j ∘ r_d max(0, n·l) (E11) and f_j ∘ r_s S_j, each only
/// where it was not skipped. A skipped term adds nothing: a light that delivers zero adds zero anyway.
/// Every product saturates instead of overflowing (docs/numerics.md, "Overflow"): ∞ · r_d = NaN where
/// a channel of r_d is 0.
template <class Real> void addTerms(const Material& material, LightTermsT<Real>& terms) {
    if (terms.skippedDiffuse != SkipReason::None) return;
    const ColorT<Real> rd = saturatingConvert<Real>(material.diffuse), rs = saturatingConvert<Real>(material.specular);
    terms.diffuse = saturateOverflow(terms.diffuse + saturateOverflow(terms.delivered * rd) * terms.lambert);
    if (terms.skippedSpecular != SkipReason::None) return;
    terms.specular = saturateOverflow(terms.specular + saturateOverflow(terms.delivered * rs) * terms.specularFactor);
}

/// The record of a point-like light (or of one area-light sample) from what it delivers at x (E9):
/// its direction's factors, why a term is skipped (a light behind the surface: E11, E13, E15 gate on
/// n·l > 0), and its terms.
template <class Real>
LightTermsT<Real> pointLikeTerms(const IncidentT<Real>& in, const Vec3T<Real>& n, const Vec3T<Real>& e,
                                 const Material& material, LightingModel model) {
    LightTermsT<Real> terms;
    terms.distance = in.distance;
    terms.attenuation = in.attenuation;
    terms.spot = in.emission;
    terms.cosAlpha = in.cosAlpha;
    terms.delivered = saturateOverflow(in.delivered);
    if (in.skipped != SkipReason::LightAtSurfacePoint) evaluateDirection(in.l, n, e, material, model, terms);
    if (in.skipped != SkipReason::None)
        terms.skippedDiffuse = terms.skippedSpecular = in.skipped;
    else if (!(terms.nDotL > Real(0)))
        terms.skippedDiffuse = terms.skippedSpecular = SkipReason::LightBehindSurface;
    classifySpecularSkip(material, model, terms);
    addTerms(material, terms);
    return terms;
}

template <class Real>
LightTermsT<Real> areaTerms(const AreaLight& light, const Vec3T<Real>& x, const Vec3T<Real>& n, const Vec3T<Real>& e,
                            const Material& material, LightingModel model) {
    // Superposition over the light's samples (E1, E21), each sample a small point emitter with its own
    // record. With the closed-form estimator the diffuse term is exact, r_d ∘ L · ∫ max(0, n·l) dω
    // (E22, photometry/area_irradiance.hpp), and only the specular term comes from the samples.
    LightTermsT<Real> terms;
    const bool closedForm = light.diffuseEstimator == AreaEstimator::ClosedForm;
    const auto samples = sampleIncidents(light, x, closedForm ? light.specularEstimator : light.diffuseEstimator);
    terms.samples = int(samples.size());
    bool anyFacing = false, anyInFront = false;
    for (const auto& in : samples) {
        const LightTermsT<Real> sample = pointLikeTerms(in, n, e, material, model);
        terms.delivered = saturateOverflow(terms.delivered + sample.delivered);
        anyFacing = anyFacing || in.skipped == SkipReason::None;
        anyInFront = anyInFront || sample.skippedDiffuse == SkipReason::None;
        terms.diffuse = saturateOverflow(terms.diffuse + sample.diffuse);
        terms.specular = saturateOverflow(terms.specular + sample.specular);
    }
    if (!closedForm && light.specularEstimator != light.diffuseEstimator) {  // a second sample set for specular
        ColorT<Real> specular;
        for (const auto& in : sampleIncidents(light, x, light.specularEstimator))
            specular = saturateOverflow(specular + pointLikeTerms(in, n, e, material, model).specular);
        terms.specular = specular;
    }
    if (closedForm) {
        const double omega = projectedSolidAngle(light, Vec3(x), Vec3(n));
        terms.diffuse = ColorT<Real>(material.diffuse) * ColorT<Real>(light.radiance) * Real(omega);
        anyFacing = seesEmittingSide(light, Vec3(x));
        anyInFront = omega > 0;
    }
    // The vectors shown are those toward the light's centre.
    const Vec3T<Real> toCenter = Vec3T<Real>(light.center) - x;
    terms.distance = glm::length(toCenter);
    if (auto l = tryNormalize(toCenter)) evaluateDirection(*l, n, e, material, model, terms);
    terms.attenuation = Real(1);
    terms.spot = Real(1);
    if (!anyFacing)
        terms.skippedDiffuse = terms.skippedSpecular = SkipReason::AreaLightFacingAway;
    else if (!anyInFront)
        terms.skippedDiffuse = terms.skippedSpecular = SkipReason::LightBehindSurface;
    classifySpecularSkip(material, model, terms);
    return terms;
}

template <class Real> Vec3T<Real> unitNormal(const Vec3T<Real>& n) {
    auto u = tryNormalize(n);
    if (!u) throw std::invalid_argument("shadeExplained: the normal has no direction (zero or not finite)");
    return *u;
}

}  // namespace

template <class Real> Vec3T<Real> eyeDirection(const Camera& camera, const Vec3T<Real>& x) {
    if (camera.viewer == ViewerMode::Infinite) return Vec3T<Real>(camera.backward());
    // A point exactly at the eye has no direction to it; the camera's backward axis is the limit
    // that keeps the picture continuous.
    return normalizeOr(Vec3T<Real>(camera.position) - x, Vec3T<Real>(camera.backward()));
}

template <class Real>
LightTermsT<Real> shadeOneLight(const Scene& scene, int lightIndex, const Vec3T<Real>& x, const Vec3T<Real>& n,
                                const Vec3T<Real>& e, const Material& material) {
    const Light& light = scene.lights.at(std::size_t(lightIndex));
    LightTermsT<Real> terms;
    if (!light.enabled) {
        terms.skippedDiffuse = terms.skippedSpecular = SkipReason::LightDisabled;
    } else {
        terms = std::visit(Overloaded{
                               [&](const AreaLight& area) { return areaTerms(area, x, n, e, material, scene.model); },
                               [&](const auto& pointLike) {
                                   return pointLikeTerms(incidentAt(pointLike, x), n, e, material, scene.model);
                               },
                           },
                           light.source);
    }
    terms.lightIndex = lightIndex;
    return terms;
}

template <class Real>
ShadeResultT<Real> shadeExplainedWithEye(const Scene& scene, const SurfacePointT<Real>& point, const Vec3T<Real>& eye) {
    ShadeResultT<Real> result;
    result.x = point.x;
    result.n = unitNormal(point.n);
    result.e = normalizeOr(eye, result.n);
    result.nDotE = glm::dot(result.n, result.e);
    result.model = scene.model;
    result.displayMode = scene.display;
    // Ambient: r_d ∘ I_a (E10).
    result.ambient =
        saturateOverflow(saturatingConvert<Real>(point.material.diffuse) * saturatingConvert<Real>(scene.ambient));
    result.lights.reserve(scene.lights.size());
    for (int j = 0; j < int(scene.lights.size()); ++j) {
        LightTermsT<Real> terms = shadeOneLight(scene, j, result.x, result.n, result.e, point.material);
        result.diffuseSum = saturateOverflow(result.diffuseSum + terms.diffuse);
        result.specularSum = saturateOverflow(result.specularSum + terms.specular);
        result.lights.push_back(terms);
    }
    result.total = saturateOverflow(result.ambient + result.diffuseSum + result.specularSum);
    result.displayed = applyDisplay(scene.display, result.total);
    return result;
}

template <class Real> ShadeResultT<Real> shadeExplained(const Scene& scene, const SurfacePointT<Real>& point) {
    return shadeExplainedWithEye(scene, point, eyeDirection<Real>(scene.camera, point.x));
}

#define LIGHTLAB_INSTANTIATE(Real)                                                                                   \
    template Vec3T<Real> eyeDirection(const Camera&, const Vec3T<Real>&);                                            \
    template LightTermsT<Real> shadeOneLight(const Scene&, int, const Vec3T<Real>&, const Vec3T<Real>&,              \
                                             const Vec3T<Real>&, const Material&);                                   \
    template ShadeResultT<Real> shadeExplainedWithEye(const Scene&, const SurfacePointT<Real>&, const Vec3T<Real>&); \
    template ShadeResultT<Real> shadeExplained(const Scene&, const SurfacePointT<Real>&);
LIGHTLAB_INSTANTIATE(float)
LIGHTLAB_INSTANTIATE(double)
#undef LIGHTLAB_INSTANTIATE

}  // namespace lightlab
