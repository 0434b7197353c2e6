#include "lightlab/lights/area_light.hpp"

#include <cmath>
#include <cstdint>

namespace lightlab {

Vec3 AreaLight::normal() const { return normalizeOr(glm::cross(edgeU, edgeV), Vec3(0, 0, 1)); }
double AreaLight::area() const { return glm::length(glm::cross(edgeU, edgeV)); }

namespace {

/// A fixed jitter in [0, 1) for stratum (i, j): a small integer hash, the same for every point x,
/// so the estimate is smooth across the image (no noise), yet not the aliasing-prone grid centre.
double jitter(std::uint32_t i, std::uint32_t j, std::uint32_t axis) {
    std::uint32_t h = i * 0x9E3779B1u ^ (j + 0x7F4A7C15u) * 0x85EBCA77u ^ axis * 0xC2B2AE3Du;
    h ^= h >> 16; h *= 0x7FEB352Du; h ^= h >> 15; h *= 0x846CA68Bu; h ^= h >> 16;
    return double(h >> 8) / double(1u << 24);
}

}  // namespace

template <class Real>
std::vector<IncidentT<Real>> sampleIncidents(const AreaLight& light, const Vec3T<Real>& x) {
    const int k = std::max(1, int(std::ceil(std::sqrt(double(std::max(1, light.samples))))));
    const int count = k * k;
    const Vec3T<Real> lightNormal(light.normal());
    const Real sampleArea = Real(light.area() / count);
    std::vector<IncidentT<Real>> samples;
    samples.reserve(std::size_t(count));
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
            const double s = (i + jitter(std::uint32_t(i), std::uint32_t(j), 0)) / k - 0.5;
            const double t = (j + jitter(std::uint32_t(i), std::uint32_t(j), 1)) / k - 0.5;
            const Vec3T<Real> y(light.center + s * light.edgeU + t * light.edgeV);
            IncidentT<Real> in;
            const Vec3T<Real> toLight = y - x;
            in.distance = glm::length(toLight);
            auto l = tryNormalize(toLight);
            if (!l) {
                in.skipped = SkipReason::LightAtSurfacePoint;
                samples.push_back(in);
                continue;
            }
            in.l = *l;
            // cos θ' at the emitter: between its normal and the direction toward x (= −l).
            Real cosEmitter = glm::dot(lightNormal, -in.l);
            if (light.twoSided) cosEmitter = std::abs(cosEmitter);
            in.cosAlpha = cosEmitter;
            if (!(cosEmitter > Real(0))) {
                in.skipped = SkipReason::AreaLightFacingAway;
                samples.push_back(in);
                continue;
            }
            // A small emitter of area A/N and radiance L has intensity L cos θ' A/N toward x;
            // the inverse square law turns it into what arrives (a physical, not optional, falloff).
            in.attenuation = Real(1) / (in.distance * in.distance);
            in.emission = cosEmitter * sampleArea;
            in.delivered = ColorT<Real>(light.radiance) * (in.emission * in.attenuation);
            samples.push_back(in);
        }
    }
    return samples;
}

template std::vector<IncidentT<float>> sampleIncidents(const AreaLight&, const Vec3T<float>&);
template std::vector<IncidentT<double>> sampleIncidents(const AreaLight&, const Vec3T<double>&);

}  // namespace lightlab
