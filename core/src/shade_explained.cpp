// The explained path (DESIGN section 1), written to be read next to the lecture:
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

/// The dot products, diffuse and specular of one (point-like) incident light, into `terms`.
/// Adds to terms.diffuse / terms.specular so that an area light can sum its samples.
template <class Real>
void accumulateIncident(const IncidentT<Real>& in, const Vec3T<Real>& n, const Vec3T<Real>& e,
                        const Material& material, LightingModel model, LightTermsT<Real>& terms) {
    if (in.skipped != SkipReason::None && in.skipped != SkipReason::ZeroIntensity) return;
    const Real nDotL = glm::dot(n, in.l);
    if (!(nDotL > Real(0))) return;  // seed: "n·l < 0: das Licht befindet sich hinter der Fläche"
    // Every product saturates instead of overflowing (docs/numerics.md, "Overflow"): ∞ · r_d = NaN
    // where a channel of r_d is 0.
    const ColorT<Real> f = saturateOverflow(in.delivered);
    const ColorT<Real> rd = saturatingConvert<Real>(material.diffuse), rs = saturatingConvert<Real>(material.specular);
    terms.diffuse = saturateOverflow(terms.diffuse + saturateOverflow(f * rd) * lambertFactor(nDotL));  // Lambert: I0 · max(0, n·l)
    if (model == LightingModel::Lambert || isBlack(rs)) return;
    // The specular power from the vectors (cosinePower): accurate for large p and q.
    Real factor = 0;
    if (model == LightingModel::Phong) {
        const Vec3T<Real> r = reflectAboutNormal(n, in.l);
        factor = phongSpecularFactor(nDotL, r, e, Real(material.shininess));
    } else {
        const Vec3T<Real> h = halfVector(in.l, e, n);
        factor = blinnPhongSpecularFactor(nDotL, n, h, Real(material.shininess));
    }
    terms.specular = saturateOverflow(terms.specular + saturateOverflow(f * rs) * factor);
}

/// Fill the geometric fields (l, r, h, dot products, factors) of `terms` for direction l.
template <class Real>
void describeGeometry(const Vec3T<Real>& l, const Vec3T<Real>& n, const Vec3T<Real>& e, const Material& material,
                      LightingModel model, LightTermsT<Real>& terms) {
    terms.l = l;
    terms.r = reflectAboutNormal(n, l);
    terms.h = halfVector(l, e, n);
    terms.nDotL = glm::dot(n, l);
    terms.rDotE = glm::dot(terms.r, e);
    terms.nDotH = glm::dot(n, terms.h);
    terms.lambert = lambertFactor(terms.nDotL);
    const Real p = Real(material.shininess);
    if (model == LightingModel::Phong) {
        terms.specularBase = clampedCosine(terms.rDotE);
        terms.specularFactor = phongSpecularFactor(terms.nDotL, terms.r, e, p);
    } else if (model == LightingModel::BlinnPhong) {
        terms.specularBase = clampedCosine(terms.nDotH);
        terms.specularFactor = blinnPhongSpecularFactor(terms.nDotL, n, terms.h, p);
    }
}

/// Name the skips of a point-like light.
template <class Real>
void classifySkips(const IncidentT<Real>& in, const Material& material, LightingModel model, LightTermsT<Real>& terms) {
    if (in.skipped != SkipReason::None) {
        terms.skippedDiffuse = terms.skippedSpecular = in.skipped;
    } else if (!(terms.nDotL > Real(0))) {
        terms.skippedDiffuse = terms.skippedSpecular = SkipReason::LightBehindSurface;
    }
    if (terms.skippedSpecular == SkipReason::None) {
        if (model == LightingModel::Lambert) terms.skippedSpecular = SkipReason::LambertModel;
        else if (isBlack(material.specular)) terms.skippedSpecular = SkipReason::ZeroSpecularColor;
    }
}

template <class Real>
LightTermsT<Real> pointLikeTerms(const IncidentT<Real>& in, const Vec3T<Real>& n, const Vec3T<Real>& e,
                                 const Material& material, LightingModel model) {
    LightTermsT<Real> terms;
    terms.distance = in.distance;
    terms.attenuation = in.attenuation;
    terms.spot = in.emission;
    terms.cosAlpha = in.cosAlpha;
    terms.delivered = saturateOverflow(in.delivered);
    if (in.skipped != SkipReason::LightAtSurfacePoint) describeGeometry(in.l, n, e, material, model, terms);
    classifySkips(in, material, model, terms);
    accumulateIncident(in, n, e, material, model, terms);
    return terms;
}

template <class Real>
LightTermsT<Real> areaTerms(const AreaLight& light, const Vec3T<Real>& x, const Vec3T<Real>& n,
                            const Vec3T<Real>& e, const Material& material, LightingModel model) {
    // Superposition over the light's samples (seed: I = Σ_j I_j), each sample a small point emitter.
    // With the closed-form estimator the diffuse term is exact, r_d ∘ L · ∫ max(0, n·l) dω
    // (photometry/area_irradiance.hpp), and only the specular term comes from the samples.
    LightTermsT<Real> terms;
    const bool closedForm = light.diffuseEstimator == AreaEstimator::ClosedForm;
    const auto samples = sampleIncidents(light, x, closedForm ? light.specularEstimator : light.diffuseEstimator);
    terms.samples = int(samples.size());
    bool anyFacing = false, anyInFront = false;
    for (const auto& in : samples) {
        terms.delivered = saturateOverflow(terms.delivered + saturateOverflow(in.delivered));
        if (in.skipped == SkipReason::None) {
            anyFacing = true;
            if (glm::dot(n, in.l) > Real(0)) anyInFront = true;
        }
        accumulateIncident(in, n, e, material, model, terms);
    }
    if (!closedForm && light.specularEstimator != light.diffuseEstimator) {  // a second sample set for specular
        LightTermsT<Real> specular;
        for (const auto& in : sampleIncidents(light, x, light.specularEstimator))
            accumulateIncident(in, n, e, material, model, specular);
        terms.specular = specular.specular;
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
    if (auto l = tryNormalize(toCenter)) describeGeometry(*l, n, e, material, model, terms);
    terms.attenuation = Real(1);
    terms.spot = Real(1);
    if (!anyFacing) terms.skippedDiffuse = terms.skippedSpecular = SkipReason::AreaLightFacingAway;
    else if (!anyInFront) terms.skippedDiffuse = terms.skippedSpecular = SkipReason::LightBehindSurface;
    if (terms.skippedSpecular == SkipReason::None) {
        if (model == LightingModel::Lambert) terms.skippedSpecular = SkipReason::LambertModel;
        else if (isBlack(material.specular)) terms.skippedSpecular = SkipReason::ZeroSpecularColor;
    }
    return terms;
}

template <class Real>
Vec3T<Real> unitNormal(const Vec3T<Real>& n) {
    auto u = tryNormalize(n);
    if (!u) throw std::invalid_argument("shadeExplained: the normal has no direction (zero or not finite)");
    return *u;
}

}  // namespace

template <class Real>
Vec3T<Real> eyeDirection(const Camera& camera, const Vec3T<Real>& x) {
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
                           light.kind);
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
    // Ambient: r_d ∘ I_a (seed: "Füge für alle Objekte einen ambienten Beleuchtungsterm ein").
    result.ambient = saturateOverflow(saturatingConvert<Real>(point.material.diffuse) * saturatingConvert<Real>(scene.ambient));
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

template <class Real>
ShadeResultT<Real> shadeExplained(const Scene& scene, const SurfacePointT<Real>& point) {
    return shadeExplainedWithEye(scene, point, eyeDirection<Real>(scene.camera, point.x));
}

#define LIGHTLAB_INSTANTIATE(Real)                                                                          \
    template Vec3T<Real> eyeDirection(const Camera&, const Vec3T<Real>&);                                 \
    template LightTermsT<Real> shadeOneLight(const Scene&, int, const Vec3T<Real>&, const Vec3T<Real>&,   \
                                             const Vec3T<Real>&, const Material&);                         \
    template ShadeResultT<Real> shadeExplainedWithEye(const Scene&, const SurfacePointT<Real>&,           \
                                                      const Vec3T<Real>&);                                 \
    template ShadeResultT<Real> shadeExplained(const Scene&, const SurfacePointT<Real>&);
LIGHTLAB_INSTANTIATE(float)
LIGHTLAB_INSTANTIATE(double)
#undef LIGHTLAB_INSTANTIATE

}  // namespace lightlab
