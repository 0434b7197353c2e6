#include "lightlab/lights/directional_light.hpp"

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const DirectionalLight& light, const Vec3T<Real>&) {
    // Seed: "jeder Punkt im Raum wird aus derselben Richtung bestrahlt": l does not depend on x.
    IncidentT<Real> in;
    in.l = Vec3T<Real>(light.direction);
    in.delivered = ColorT<Real>(light.intensity);
    if (isBlack(in.delivered)) in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const DirectionalLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const DirectionalLight&, const Vec3T<double>&);

}  // namespace lightlab
