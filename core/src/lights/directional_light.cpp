// The directional light: incidence, scene fields and description. It has no finite power: it
// delivers I at every point of space.
#include "lightlab/lights/directional_light.hpp"

#include "light_type.hpp"

namespace lightlab {

/// What the light delivers at x (E9): f = I from the fixed direction l (E4), with no attenuation.
template <class Real> IncidentT<Real> incidentAt(const DirectionalLight& light, const Vec3T<Real>&) {
    // Every point of space is lit from the same direction: l does not depend on x.
    IncidentT<Real> in;
    // Scene files store a unit direction; one set in code need not be (a zero one falls back to +z,
    // the default) -- l must be unit at the point of use (conventions.hpp).
    in.l = normalizeOr(Vec3T<Real>(light.direction), Vec3T<Real>(0, 0, 1));
    in.delivered = saturatingConvert<Real>(light.intensity);  // 1e300 is +∞ as a float (docs/numerics.md)
    if (isBlack(in.delivered)) in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const DirectionalLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const DirectionalLight&, const Vec3T<double>&);

namespace detail {

const LightType kDirectionalLightType = {
    "directional",
    [](FieldReader& r, const std::string&, std::string& fields) -> LightSource {
        DirectionalLight d;
        d.direction = r.direction("direction");
        d.intensity = r.color("intensity", d.intensity);
        fields = "direction, intensity";
        return d;
    },
    [](const LightSource& s, OrderedJson& j) {
        const auto& d = std::get<DirectionalLight>(s);
        j["direction"] = vecJson(d.direction);
        j["intensity"] = rgbJson(d.intensity);
    },
    [](const LightSource& s) {
        const auto& d = std::get<DirectionalLight>(s);
        return "toward " + vecText(d.direction) + ", " + intensityText(d.intensity);
    },
    [](const LightSource&) -> std::optional<Color> { return std::nullopt; },  // E23 diverges: lit everywhere
    [](const LightSource& s) { return std::get<DirectionalLight>(s).direction; },
    [](LightSource& s, const Vec3& v) {
        auto& d = std::get<DirectionalLight>(s);
        d.direction = normalizeOr(v, d.direction);
    },
    [](const LightSource&) -> const Attenuation* { return nullptr; },
};

}  // namespace detail

}  // namespace lightlab
