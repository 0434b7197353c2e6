#include "lightlab/lights/spot_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const SpotLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in;
    const Vec3T<Real> toLight = Vec3T<Real>(light.position) - x;
    in.distance = scaledLength(toLight);  // no overflow to ∞ (docs/numerics.md, "Lengths and directions")
    auto l = tryNormalize(toLight);
    if (!l) {
        in.skipped = SkipReason::LightAtSurfacePoint;
        in.distance = 0;
        return in;
    }
    in.l = *l;
    in.attenuation = attenuationFactor<Real>(light.attenuation, in.distance);
    // α is the angle between the cone axis and the ray from the light to x, i.e. −l. The cone test and
    // cos^n α use the chord |axis + l|, not 1 − cos α: a 0.01° cone or n = 1e6 stay accurate in float
    // (docs/numerics.md, "Spot cone", "Exponents").
    // Scene files store a unit axis; one set in code need not be (a zero axis falls back to the default).
    const Vec3T<Real> axis = normalizeOr(Vec3T<Real>(light.axis), Vec3T<Real>(0, 0, -1));
    in.cosAlpha = glm::dot(axis, -in.l);
    const bool inside = insideSpotCone(axis, in.l, light.cutoffDeg);
    in.emission = inside ? cosinePower(axis, Vec3T<Real>(-in.l), Real(light.exponent)) : Real(0);
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * (in.attenuation * in.emission));
    if (!inside)
        in.skipped = SkipReason::OutsideSpotCone;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const SpotLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const SpotLight&, const Vec3T<double>&);

}  // namespace lightlab
