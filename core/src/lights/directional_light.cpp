#include "lightlab/lights/directional_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const DirectionalLight& light, const Vec3T<Real>&) {
    // Seed: "jeder Punkt im Raum wird aus derselben Richtung bestrahlt": l does not depend on x.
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

}  // namespace lightlab
