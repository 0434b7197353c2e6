#include "lightlab/lights/spot_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const SpotLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;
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
