// The point light: incidence, scene fields, description and power.
#include "lightlab/lights/point_light.hpp"

#include <numbers>
#include <sstream>

#include "light_type.hpp"

namespace lightlab {

/// What the light delivers at x (E9): f = I · attenuation (E3, E6).
template <class Real> IncidentT<Real> incidentAt(const PointLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;  // no direction to light from
    // Saturated: I · 1e30 (the attenuation cap) can exceed float's range (docs/numerics.md, "Overflow").
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * in.attenuation);
    if (isBlack(in.delivered)) in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const PointLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const PointLight&, const Vec3T<double>&);

/// E23: I is the same in every direction, Φ = 4π I.
Color emittedFlux(const PointLight& light) { return light.intensity * (4 * std::numbers::pi); }

namespace detail {

const LightType kPointLightType = {
    "point",
    [](FieldReader& r, const std::string&, std::string& fields) -> LightSource {
        PointLight p;
        p.position = r.vec3("position");
        p.intensity = r.color("intensity", p.intensity);
        p.attenuation = readAttenuation(r);
        fields = "position, intensity, attenuation";
        return p;
    },
    [](const LightSource& s, OrderedJson& j) {
        const auto& p = std::get<PointLight>(s);
        j["position"] = vecJson(p.position);
        j["intensity"] = rgbJson(p.intensity);
        j["attenuation"] = attenuationJson(p.attenuation);
    },
    [](const LightSource& s) {
        const auto& p = std::get<PointLight>(s);
        return "at " + vecText(p.position) + ", " + intensityText(p.intensity);
    },
    [](const LightSource& s) -> std::optional<Color> { return emittedFlux(std::get<PointLight>(s)); },
    [](const LightSource& s) { return std::get<PointLight>(s).position; },
    [](LightSource& s, const Vec3& v) { std::get<PointLight>(s).position = v; },
    [](const LightSource& s) -> const Attenuation* { return &std::get<PointLight>(s).attenuation; },
};

}  // namespace detail

}  // namespace lightlab
