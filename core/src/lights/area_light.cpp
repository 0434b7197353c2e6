#include "lightlab/lights/area_light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "lightlab/photometry/area_sampling.hpp"

namespace lightlab {

std::string_view toString(AreaShape s) {
    switch (s) {
        case AreaShape::Rectangle: return "rectangle";
        case AreaShape::Disk: return "disk";
        case AreaShape::Polygon: return "polygon";
    }
    return "rectangle";
}

std::string_view toString(AreaEstimator e) {
    switch (e) {
        case AreaEstimator::ClosedForm: return "closed-form";
        case AreaEstimator::Stratified: return "stratified";
        case AreaEstimator::UniformArea: return "uniform";
        case AreaEstimator::SolidAngle: return "solid-angle";
    }
    return "stratified";
}

Vec3 AreaLight::normal() const {
    switch (shape) {
        case AreaShape::Rectangle: return normalizeOr(glm::cross(edgeU, edgeV), Vec3(0, 0, 1));
        case AreaShape::Disk: return normalizeOr(diskNormal, Vec3(0, 0, 1));
        case AreaShape::Polygon: {  // Newell's normal: robust for any planar polygon, front by the winding
            Vec3 sum(0);
            for (std::size_t i = 0; i < polygonOffsets.size(); ++i)
                sum += glm::cross(polygonOffsets[i], polygonOffsets[(i + 1) % polygonOffsets.size()]);
            return normalizeOr(sum, Vec3(0, 0, 1));
        }
    }
    return Vec3(0, 0, 1);
}

double AreaLight::area() const {
    switch (shape) {
        case AreaShape::Rectangle: return glm::length(glm::cross(edgeU, edgeV));
        case AreaShape::Disk: return std::numbers::pi * radius * radius;
        case AreaShape::Polygon: {
            Vec3 sum(0);
            for (std::size_t i = 0; i < polygonOffsets.size(); ++i)
                sum += glm::cross(polygonOffsets[i], polygonOffsets[(i + 1) % polygonOffsets.size()]);
            return 0.5 * glm::length(sum);
        }
    }
    return 0;
}

std::vector<Point3> AreaLight::corners() const {
    std::vector<Point3> c;
    if (shape == AreaShape::Rectangle) {
        const Vec3 hu = 0.5 * edgeU, hv = 0.5 * edgeV;
        c = {center - hu - hv, center + hu - hv, center + hu + hv, center - hu + hv};
    } else if (shape == AreaShape::Polygon) {
        for (const Vec3& o : polygonOffsets) c.push_back(center + o);
    }
    return c;
}

void AreaLight::tangents(Vec3& first, Vec3& second) const {
    const Vec3 m = normal();
    first = shape == AreaShape::Rectangle ? normalizeOr(edgeU, anyPerpendicular(m))
          : shape == AreaShape::Polygon && !polygonOffsets.empty() ? normalizeOr(polygonOffsets[0], anyPerpendicular(m))
                                                                   : anyPerpendicular(m);
    first = normalizeOr(first - glm::dot(first, m) * m, anyPerpendicular(m));
    second = glm::cross(m, first);
}

template <class Real>
std::vector<IncidentT<Real>> sampleIncidents(const AreaLight& light, const Vec3T<Real>& x, AreaEstimator estimator) {
    const std::vector<AreaSample> samples = sampleAreaLight(light, Vec3(x), estimator, light.samples, 0);
    std::vector<IncidentT<Real>> incidents;
    incidents.reserve(samples.size());
    for (const AreaSample& s : samples) {
        IncidentT<Real> in;
        in.l = Vec3T<Real>(s.l);
        in.distance = Real(s.distance);
        if (s.status != AreaSampleStatus::Emits) {
            in.skipped = s.distance > 0 ? SkipReason::AreaLightFacingAway : SkipReason::LightAtSurfacePoint;
            incidents.push_back(in);
            continue;
        }
        // A small emitter of weight w toward x delivers L · w. Shown as the inverse-square law times an
        // "emission" w d² (= cos θ' · A/N for the area estimators: the patch's intensity L cos θ' dA / L).
        // Saturated (docs/numerics.md, "Overflow"): a point within ~1e-19 of a sample has a weight beyond
        // float's range, and ∞ × a radiance channel of 0 would be NaN. The inverse square is capped
        // at 1e30 like a point light's attenuation.
        constexpr Real top = std::numeric_limits<Real>::max();
        in.attenuation = Real(std::min(1.0 / (s.distance * s.distance), 1e30));
        in.emission = Real(std::min(s.weight * s.distance * s.distance, double(top)));
        const double cosEmitter = glm::dot(light.normal(), -s.l);
        in.cosAlpha = Real(light.twoSided ? std::abs(cosEmitter) : cosEmitter);
        in.delivered = saturateOverflow(saturatingConvert<Real>(light.radiance) * Real(std::min(s.weight, double(top))));
        incidents.push_back(in);
    }
    return incidents;
}

template <class Real>
std::vector<IncidentT<Real>> sampleIncidents(const AreaLight& light, const Vec3T<Real>& x) {
    return sampleIncidents(light, x, samplingEstimatorOf(light));
}

template std::vector<IncidentT<float>> sampleIncidents(const AreaLight&, const Vec3T<float>&);
template std::vector<IncidentT<double>> sampleIncidents(const AreaLight&, const Vec3T<double>&);
template std::vector<IncidentT<float>> sampleIncidents(const AreaLight&, const Vec3T<float>&, AreaEstimator);
template std::vector<IncidentT<double>> sampleIncidents(const AreaLight&, const Vec3T<double>&, AreaEstimator);

}  // namespace lightlab
