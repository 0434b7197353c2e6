#include "lightlab/lights/goniometric_light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
    // Saturated to Real's range: a table value near float's limit, or Catmull-Rom's overshoot above it,
    // would be ∞ as a float (found by fuzz_shading).
    in.emission = Real(std::min(light.table.sample(thetaDeg, phiDeg), double(std::numeric_limits<Real>::max())));
    // Saturated like the point light: the attenuation cap (1e30) × a table value (up to 1e30 in a file)
    // exceeds float's range, and ∞ × a channel of 0 would be NaN. So the scalar factor saturates
    // first, then the colour (docs/numerics.md, "Overflow").
    const Real factor = std::min(in.attenuation * in.emission, std::numeric_limits<Real>::max());
    in.delivered = saturateOverflow(saturatingConvert<Real>(light.intensity) * factor);
    if (!light.table.contains(thetaDeg, phiDeg))
        in.skipped = SkipReason::OutsideGoniometricTable;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const GoniometricLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const GoniometricLight&, const Vec3T<double>&);

}  // namespace lightlab
