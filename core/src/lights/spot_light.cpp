// The spot light: incidence, scene fields, description and power.
#include "lightlab/lights/spot_light.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "light_type.hpp"

namespace lightlab {

/// What the light delivers at x (E9): f = I0 · attenuation (E6) · the spot falloff (E7).
template <class Real> IncidentT<Real> incidentAt(const SpotLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;
    // α is the angle between the cone axis and the ray from the light to x, i.e. −l. The cone test and
    // cos^n α use the chord |axis + l|, not 1 − cos α: a 0.01° cone or n = 1e6 stay accurate in float
    // (docs/numerics.md, "Spot cone", "Exponents").
    // Scene files store a unit axis; one set in code need not be (a zero axis falls back to the default).
    const Vec3T<Real> axis = normalizeOr(Vec3T<Real>(light.axis), Vec3T<Real>(0, 0, -1));
    in.cosAlpha = glm::dot(axis, -in.l);
    in.emission = spotFactor(axis, in.l, light.cutoffDeg, Real(light.exponent));                                 // E7
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * (in.attenuation * in.emission));  // E9
    // A factor of 0 is either outside the cone or cos^n α underflowing inside it: only the first is a
    // cone skip (the cone test repeats only where the factor is 0).
    if (in.emission == Real(0) && !insideSpotCone(axis, in.l, light.cutoffDeg))
        in.skipped = SkipReason::OutsideSpotCone;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const SpotLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const SpotLight&, const Vec3T<double>&);

Color emittedFlux(const SpotLight& light) {
    // E23 with I(α) = I0 · max(0, cos α)^n inside the cone α ≤ Θ (E7), around the axis:
    // Φ = 2π I0 ∫_0^Θ max(0, cos α)^n sin α dα. For n > 0 the clamp ends the integral at 90°:
    // Φ = 2π I0 (1 − cos^(n+1) min(Θ, 90°)) / (n + 1). For n = 0 the factor is 1 in the whole cone
    // (0^0 = 1, E17): Φ = 2π I0 (1 − cos Θ).
    const double cutoff = std::clamp(light.cutoffDeg, 0.0, 180.0) * std::numbers::pi / 180.0;
    const double n = light.exponent;
    if (!(n > 0)) return light.intensity * (2 * std::numbers::pi * (1 - std::cos(cutoff)));
    const double edge = std::min(cutoff, std::numbers::pi / 2);
    return light.intensity * (2 * std::numbers::pi * (1 - std::pow(std::cos(edge), n + 1)) / (n + 1));
}

namespace detail {

const LightType kSpotLightType = {
    "spot",
    [](FieldReader& r, const std::string&, std::string& fields) -> LightSource {
        SpotLight s;
        s.position = r.vec3("position");
        s.axis = r.direction("axis");
        s.cutoffDeg = r.numberInRange("cutoff_deg", s.cutoffDeg, 0, 180, true, "(0, 180] degrees");
        s.exponent = r.numberInRange("exponent", s.exponent, 0, 1e9, false, "[0, 1e9]");
        s.intensity = r.color("intensity", s.intensity);
        s.attenuation = readAttenuation(r);
        fields = "position, axis, cutoff_deg, exponent, intensity, attenuation";
        return s;
    },
    [](const LightSource& source, OrderedJson& j) {
        const auto& s = std::get<SpotLight>(source);
        j["position"] = vecJson(s.position);
        j["axis"] = vecJson(s.axis);
        j["cutoff_deg"] = s.cutoffDeg;
        j["exponent"] = s.exponent;
        j["intensity"] = rgbJson(s.intensity);
        j["attenuation"] = attenuationJson(s.attenuation);
    },
    [](const LightSource& source) {
        const auto& s = std::get<SpotLight>(source);
        std::ostringstream out;
        out << "at " << vecText(s.position) << ", axis " << vecText(s.axis) << ", cutoff " << s.cutoffDeg
            << " deg, exponent " << s.exponent << ", " << intensityText(s.intensity);
        return out.str();
    },
    [](const LightSource& s) -> std::optional<Color> { return emittedFlux(std::get<SpotLight>(s)); },
    [](const LightSource& s) { return std::get<SpotLight>(s).position; },
    [](LightSource& s, const Vec3& v) { std::get<SpotLight>(s).position = v; },
    [](const LightSource& s) -> const Attenuation* { return &std::get<SpotLight>(s).attenuation; },
};

}  // namespace detail

}  // namespace lightlab
