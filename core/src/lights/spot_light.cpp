#include "lightlab/lights/spot_light.hpp"

#include <numbers>

namespace lightlab {

template <class Real>
IncidentT<Real> incidentAt(const SpotLight& light, const Vec3T<Real>& x) {
    IncidentT<Real> in;
    const Vec3T<Real> toLight = Vec3T<Real>(light.position) - x;
    in.distance = glm::length(toLight);
    auto l = tryNormalize(toLight);
    if (!l) {
        in.skipped = SkipReason::LightAtSurfacePoint;
        in.distance = 0;
        return in;
    }
    in.l = *l;
    in.attenuation = attenuationFactor<Real>(light.attenuation, in.distance);
    // α is the angle between the cone axis and the ray from the light to x, i.e. −l.
    in.cosAlpha = glm::dot(Vec3T<Real>(light.axis), -in.l);
    // cos Θ in double, then rounded: cutoff 180° must give exactly −1 so that every direction is inside.
    const Real cosCutoff = Real(std::cos(light.cutoffDeg * std::numbers::pi / 180.0));
    in.emission = spotFactor<Real>(in.cosAlpha, light.cutoffDeg >= 180 ? Real(-1) : cosCutoff, Real(light.exponent));
    in.delivered = ColorT<Real>(light.intensity) * (in.attenuation * in.emission);
    if (in.cosAlpha < cosCutoff && light.cutoffDeg < 180)
        in.skipped = SkipReason::OutsideSpotCone;
    else if (isBlack(in.delivered))
        in.skipped = SkipReason::ZeroIntensity;
    return in;
}

template IncidentT<float> incidentAt(const SpotLight&, const Vec3T<float>&);
template IncidentT<double> incidentAt(const SpotLight&, const Vec3T<double>&);

}  // namespace lightlab
