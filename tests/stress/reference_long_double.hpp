#pragma once
// An independent evaluation of the lecture's model (E16, docs/equations.md) in long double (x86-64: 64-bit
// mantissa, ε = 1.1e-19), written from the formulas alone in the most direct form: acos-free but
// otherwise naive (pow of the dot product, cosine comparison for the cone, 1/sqrt normalisation).
// It shares no formula with core, only the input structs. At long double precision the naive forms
// are accurate enough to check core's double path: for p = 1e6 the naive pow loses p·ε ≈ 1e-13.
// Used by the error measurement (error_measurement.cpp) as the cross-check of the double reference.
#include <cmath>

#include "lightlab/scene.hpp"

namespace stress {

using LD = long double;

struct VL {
    LD x = 0, y = 0, z = 0;
};
inline VL vl(const lightlab::Vec3& v) { return {LD(v.x), LD(v.y), LD(v.z)}; }
inline VL add(VL a, VL b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline VL sub(VL a, VL b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline VL scale(VL a, LD s) { return {a.x * s, a.y * s, a.z * s}; }
inline LD dotL(VL a, VL b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline VL unitL(VL a) { return scale(a, 1 / std::sqrt(dotL(a, a))); }

struct ColorL {
    LD c[3] = {0, 0, 0};
};
inline ColorL cl(const lightlab::Color& c) { return {{LD(c.r), LD(c.g), LD(c.b)}}; }

/// One light's terms and the total, as the lecture writes them.
struct ReferenceTerms {
    ColorL diffuse, specular, total;
    LD spot = 1;                    ///< cos^n α inside the cone, 0 outside (1 for lights that are not spots)
    LD nDotL = 0;                   ///< for classifying decision boundaries
    LD cosAlpha = 1;                ///< spot only: cosine between the axis and −l
    LD cosAlphaMinusCosCutoff = 1;  ///< spot only: how far inside the cone (in cos α), negative outside
    LD specularCosine = 1;          ///< r·e (Phong) or n·h (Blinn-Phong)
    LD lPlusELength = 2;            ///< |l + e| (0: the half vector is undefined)
};

/// The model for one light (scene.lights[0]) at x with normal n (any length) and eye direction e (any length).
inline ReferenceTerms referenceShade(const lightlab::Scene& scene, const lightlab::Vec3& xIn, const lightlab::Vec3& nIn,
                                     const lightlab::Vec3& eIn, const lightlab::Material& m) {
    using namespace lightlab;
    ReferenceTerms out;
    const VL x = vl(xIn), n = unitL(vl(nIn)), e = unitL(vl(eIn));
    const ColorL rd = cl(m.diffuse), rs = cl(m.specular), ia = cl(scene.ambient);
    for (int c = 0; c < 3; ++c) out.total.c[c] = rd.c[c] * ia.c[c];
    if (scene.lights.empty()) return out;
    const Light& light = scene.lights[0];
    VL l;
    LD f = 1;
    ColorL intensity;
    auto attenuate = [](const Attenuation& a, LD d) {
        const LD denominator = LD(a.constant) + LD(a.linear) * d + LD(a.quadratic) * d * d;
        return 1 / denominator;
    };
    if (const auto* d = std::get_if<DirectionalLight>(&light.source)) {
        l = unitL(vl(d->direction));
        intensity = cl(d->intensity);
    } else if (const auto* p = std::get_if<PointLight>(&light.source)) {
        const VL toLight = sub(vl(p->position), x);
        const LD dist = std::sqrt(dotL(toLight, toLight));
        l = scale(toLight, 1 / dist);
        f = attenuate(p->attenuation, dist);
        intensity = cl(p->intensity);
    } else if (const auto* s = std::get_if<SpotLight>(&light.source)) {
        const VL toLight = sub(vl(s->position), x);
        const LD dist = std::sqrt(dotL(toLight, toLight));
        l = scale(toLight, 1 / dist);
        f = attenuate(s->attenuation, dist);
        const LD cosAlpha = dotL(unitL(vl(s->axis)), scale(l, -1));
        const LD cosCutoff =
            s->cutoffDeg >= 180 ? LD(-1) : std::cos(LD(s->cutoffDeg) * 3.14159265358979323846264338327950288L / 180);
        out.cosAlpha = cosAlpha;
        out.cosAlphaMinusCosCutoff = cosAlpha - cosCutoff;
        if (cosAlpha < cosCutoff)
            out.spot = 0;
        else if (s->exponent == 0)
            out.spot = 1;
        else
            out.spot = cosAlpha > 0 ? std::pow(cosAlpha, LD(s->exponent)) : LD(0);
        f *= out.spot;
        intensity = cl(s->intensity);
    } else {
        return out;  // goniometric and area lights are not part of the measurement
    }
    const LD nl = dotL(n, l);
    out.nDotL = nl;
    out.lPlusELength = std::sqrt(dotL(add(l, e), add(l, e)));
    LD specular = 0;
    if (scene.model == LightingModel::Phong) {
        const VL r = sub(scale(n, 2 * nl), l);
        out.specularCosine = dotL(r, e);
    } else if (scene.model == LightingModel::BlinnPhong) {
        out.specularCosine = dotL(n, unitL(add(l, e)));
    }
    if (nl > 0 && scene.model != LightingModel::Lambert) {
        if (m.shininess == 0)
            specular = 1;
        else
            specular = out.specularCosine > 0 ? std::pow(out.specularCosine, LD(m.shininess)) : LD(0);
    }
    const LD lambert = nl > 0 ? nl : LD(0);
    for (int c = 0; c < 3; ++c) {
        out.diffuse.c[c] = intensity.c[c] * f * rd.c[c] * lambert;
        out.specular.c[c] = intensity.c[c] * f * rs.c[c] * specular;
        out.total.c[c] += out.diffuse.c[c] + out.specular.c[c];
    }
    return out;
}

}  // namespace stress
