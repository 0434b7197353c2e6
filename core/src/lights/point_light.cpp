#include "lightlab/lights/point_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const PointLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in;
    const Vec3T<Real> toLight = Vec3T<Real>(light.position) - x;
    // scaledLength, not glm::length: a light 2e19 away would be at distance ∞ in float
    // (docs/numerics.md, "Lengths and directions").
    in.distance = scaledLength(toLight);
    auto l = tryNormalize(toLight);
    if (!l) {  // the light sits on the point: no direction to light from
        in.skipped = SkipReason::LightAtSurfacePoint;
        in.distance = 0;
        return in;
    }
    in.l = *l;
    in.attenuation = attenuationFactor<Real>(light.attenuation, in.distance);
    // Saturated: I · 1e30 (the attenuation cap) can exceed float's range (docs/numerics.md, "Overflow").
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * in.attenuation);
    if (isBlack(in.delivered)) in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const PointLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const PointLight&, const Vec3T<double>&);

}  // namespace lightlab
