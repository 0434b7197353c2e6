#include "lightlab/lights/point_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const PointLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;  // no direction to light from
    // Saturated: I · 1e30 (the attenuation cap) can exceed float's range (docs/numerics.md, "Overflow").
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * in.attenuation);
    if (isBlack(in.delivered)) in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const PointLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const PointLight&, const Vec3T<double>&);

}  // namespace lightlab
