#include "lightlab/lights/goniometric_light.hpp"

#include <cmath>
#include <numbers>

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const GoniometricLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in = incidentTowardPosition(light.position, light.attenuation, x);
    if (in.skipped == SkipReason::LightAtSurfacePoint) return in;

    // The direction of emission, −l, in the light's frame: θ from the axis, φ around it from phiZero.
    // atan2 of (sine, cosine) instead of acos: accurate near 0° and 180° (docs/numerics.md).
    const Vec3 w = -Vec3(in.l);
    const Vec3 phi90 = glm::cross(light.axis, light.phiZero);
    const double along = glm::dot(w, light.axis);
    const double u = glm::dot(w, light.phiZero), v = glm::dot(w, phi90);
    const double thetaDeg = std::atan2(std::hypot(u, v), along) * 180.0 / std::numbers::pi;
    double phiDeg = std::atan2(v, u) * 180.0 / std::numbers::pi;
    if (phiDeg < 0) phiDeg += 360.0;
    in.cosAlpha = Real(along);
    in.emission = Real(light.table.sample(thetaDeg, phiDeg));
    // Saturated like the point light: candela × the attenuation cap can exceed float's range.
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * (in.attenuation * in.emission));
    if (!light.table.contains(thetaDeg, phiDeg))
        in.skipped = SkipReason::OutsideGoniometricTable;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const GoniometricLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const GoniometricLight&, const Vec3T<double>&);

}  // namespace lightlab
