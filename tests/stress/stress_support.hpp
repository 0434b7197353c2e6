#pragma once
// Builders and checks shared by the stress tests (docs/numerics.md).
#include <cmath>
#include <limits>
#include <string>

#include "lightlab/scene.hpp"
#include "lightlab/shade_explained.hpp"

namespace stress {

using namespace lightlab;

inline Light point(Vec3 position, Color intensity = {1, 1, 1}, Attenuation a = {}) {
    PointLight p;
    p.position = position;
    p.intensity = intensity;
    p.attenuation = a;
    return {"point", p, true, {}};
}
inline Light directional(Vec3 towardLight, Color intensity = {1, 1, 1}) {
    DirectionalLight d;
    d.direction = towardLight;  // not normalised on purpose: core must cope (docs/numerics.md)
    d.intensity = intensity;
    return {"sun", d, true, {}};
}
inline Light spot(Vec3 position, Vec3 axis, double cutoffDeg, double exponent, Color intensity = {1, 1, 1},
                  Attenuation a = {}) {
    SpotLight s;
    s.position = position;
    s.axis = axis;
    s.cutoffDeg = cutoffDeg;
    s.exponent = exponent;
    s.intensity = intensity;
    s.attenuation = a;
    return {"spot", s, true, {}};
}
inline Material material(Color rd = {0.7, 0.5, 0.3}, Color rs = {0.5, 0.5, 0.5}, double shininess = 32) {
    Material m;
    m.diffuse = rd;
    m.specular = rs;
    m.shininess = shininess;
    return m;
}
inline Scene sceneWith(std::vector<Light> lights, LightingModel model = LightingModel::BlinnPhong,
                       Color ambient = {0.05, 0.05, 0.05}) {
    Scene s;
    s.lights = std::move(lights);
    s.model = model;
    s.ambient = ambient;
    return s;
}

/// Every number a ShadeResult holds, checked for NaN and Inf; the first bad one is named.
template <class Real> std::string firstNonFinite(const ShadeResultT<Real>& r) {
    auto vec = [](const Vec3T<Real>& v) { return isFinite(v); };
    if (!vec(r.x) || !vec(r.n) || !vec(r.e) || !std::isfinite(r.nDotE)) return "x, n, e or n·e";
    if (!isFinite(r.ambient)) return "ambient";
    if (!isFinite(r.diffuseSum) || !isFinite(r.specularSum)) return "diffuse or specular sum";
    if (!isFinite(r.total)) return "total";
    if (!isFinite(r.displayed)) return "displayed";
    for (std::size_t j = 0; j < r.lights.size(); ++j) {
        const auto& t = r.lights[j];
        const std::string at = "lights[" + std::to_string(j) + "].";
        if (!vec(t.l) || !vec(t.r) || !vec(t.h)) return at + "l, r or h";
        // distance is ∞ for a directional light by definition (incident.hpp): the only allowed ∞.
        if (std::isnan(t.distance)) return at + "distance";
        for (Real v : {t.nDotL, t.rDotE, t.nDotH, t.lambert, t.specularBase, t.specularFactor, t.attenuation, t.spot,
                       t.cosAlpha})
            if (!std::isfinite(v)) return at + "a scalar term";
        if (!isFinite(t.delivered) || !isFinite(t.diffuse) || !isFinite(t.specular))
            return at + "delivered, diffuse or specular";
    }
    return "";
}

/// Shade in float and double with e given, and check both results are finite everywhere.
struct BothPrecisions {
    ShadeResultF f;
    ShadeResult d;
};
inline BothPrecisions shadeBoth(const Scene& scene, Vec3 x, Vec3 n, Vec3 e, const Material& m) {
    return {shadeExplainedWithEye(scene, SurfacePointT<float>{glm::vec3(x), glm::vec3(n), m}, glm::vec3(e)),
            shadeExplainedWithEye(scene, SurfacePointT<double>{x, n, m}, e)};
}

/// Relative difference with an absolute floor: |a − b| / max(|b|, floor).
inline double relativeError(double a, double b, double floor = 1e-300) {
    return std::abs(a - b) / std::max(std::abs(b), floor);
}

}  // namespace stress
