// Sampling estimators of an area light's ∫ g(ω) dω (area_sampling.hpp; docs/photometry.md).
#include "lightlab/photometry/area_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lightlab/photometry/area_irradiance.hpp"
#include "lightlab/photometry/random.hpp"

namespace lightlab {

namespace {

constexpr double kPi = std::numbers::pi;

/// Shirley and Chiu's concentric map of the unit square onto the unit disk (area-preserving, and it
/// keeps strata compact, unlike r = √u).
void concentricDisk(double u1, double u2, double& x, double& y) {
    const double a = 2 * u1 - 1, b = 2 * u2 - 1;
    if (a == 0 && b == 0) {
        x = y = 0;
        return;
    }
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = (kPi / 4) * (b / a);
    } else {
        r = b;
        phi = kPi / 2 - (kPi / 4) * (a / b);
    }
    x = r * std::cos(phi);
    y = r * std::sin(phi);
}

/// An area sample at y: l, distance and the weight A cos θ' / (count d²) (pdf 1/A per point).
AreaSample areaSample(const AreaLight& light, const Vec3& m, const Vec3& x, const Point3& y, double area, int count) {
    AreaSample s;
    s.y = y;
    const Vec3 toLight = y - x;
    s.distance = glm::length(toLight);
    if (!(s.distance > 0)) {
        s.status = AreaSampleStatus::BackOfLight;
        return s;
    }
    s.l = toLight / s.distance;
    double cosEmitter = glm::dot(m, -s.l);  // θ' at the emitter, toward x (m: the light's unit normal)
    if (light.twoSided) cosEmitter = std::abs(cosEmitter);
    if (!(cosEmitter > 0)) {
        s.status = AreaSampleStatus::BackOfLight;
        return s;
    }
    s.weight = area * cosEmitter / (count * s.distance * s.distance);
    return s;
}

/// Arvo (1995), "Stratified sampling of spherical triangles": (u1, u2) ↦ a direction uniform over the
/// spherical triangle ABC (unit vectors). What depends only on the triangle is computed once.
struct SphericalTriangle {
    Vec3 A, B, C, Cperp;  ///< Cperp: the unit part of C perpendicular to A
    double alpha = 0, area = 0, cosAlpha = 1, sinAlpha = 0, cosC = 1;

    SphericalTriangle(const Vec3& a, const Vec3& b, const Vec3& c) : A(a), B(b), C(c) {
        auto angleAt = [](const Vec3& P, const Vec3& Q, const Vec3& R) {  // the triangle's angle at vertex P
            const Vec3 u = glm::cross(P, Q), v = glm::cross(P, R);
            return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
        };
        alpha = angleAt(A, B, C);
        area = alpha + angleAt(B, C, A) + angleAt(C, A, B) - kPi;  // Girard: the spherical excess
        cosAlpha = std::cos(alpha);
        sinAlpha = std::sin(alpha);
        cosC = glm::dot(A, B);  // cos of the arc c = AB
        Cperp = normalizeOr(C - glm::dot(C, A) * A, anyPerpendicular(A));
    }

    Vec3 sample(double u1, double u2) const {
        const double subArea = u1 * area;  // the sub-triangle A B Ĉ of this area
        const double s = std::sin(subArea - alpha), t = std::cos(subArea - alpha);
        const double u = t - cosAlpha;
        const double v = s + sinAlpha * cosC;
        const double denominator = (v * s + u * t) * sinAlpha;
        const double q = denominator != 0 ? std::clamp(((v * t - u * s) * cosAlpha - v) / denominator, -1.0, 1.0) : 1.0;
        const Vec3 Chat = q * A + std::sqrt(std::max(0.0, 1 - q * q)) * Cperp;  // the new third vertex
        const double z = 1 - u2 * (1 - glm::dot(Chat, B));                      // cos of the angle from B along B Ĉ
        const Vec3 Bperp = normalizeOr(Chat - glm::dot(Chat, B) * B, anyPerpendicular(B));
        return glm::normalize(z * B + std::sqrt(std::max(0.0, 1 - z * z)) * Bperp);
    }
};

/// Choose one of several parts by a cumulative weight table with u, and reuse u within the part.
std::size_t choosePart(const std::vector<double>& cumulative, double& u) {
    const double total = cumulative.back();
    std::size_t k = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u * total) - cumulative.begin());
    k = std::min(k, cumulative.size() - 1);
    const double lo = k == 0 ? 0 : cumulative[k - 1];
    const double span = cumulative[k] - lo;
    u = span > 0 ? std::clamp((u * total - lo) / span, 0.0, 1.0) : 0.5;
    return k;
}

/// Uniform points on the light's area from the unit square, with the polygon's fan prepared once.
class AreaPointMap {
public:
    explicit AreaPointMap(const AreaLight& light) : light_(light) {
        if (light.shape == AreaShape::Polygon) {
            corners_ = light.corners();
            double total = 0;
            for (std::size_t i = 1; i + 1 < corners_.size(); ++i) {
                total += 0.5 * glm::length(glm::cross(corners_[i] - corners_[0], corners_[i + 1] - corners_[0]));
                cumulative_.push_back(total);
            }
        } else if (light.shape == AreaShape::Disk) {
            light.tangents(t1_, t2_);
        }
    }
    Point3 operator()(double u1, double u2) const {
        switch (light_.shape) {
            case AreaShape::Rectangle: return light_.center + (u1 - 0.5) * light_.edgeU + (u2 - 0.5) * light_.edgeV;
            case AreaShape::Disk: {
                double a, b;
                concentricDisk(u1, u2, a, b);
                return light_.center + light_.radius * (a * t1_ + b * t2_);
            }
            case AreaShape::Polygon: {
                if (cumulative_.empty()) return light_.center;  // fewer than 3 vertices: no area
                const std::size_t tri = choosePart(cumulative_, u1);
                // The square-root map of the unit square onto a triangle (uniform in area).
                const double r = std::sqrt(u1);
                return (1 - r) * corners_[0] + r * (1 - u2) * corners_[tri + 1] + r * u2 * corners_[tri + 2];
            }
        }
        return light_.center;
    }

private:
    const AreaLight& light_;
    std::vector<Point3> corners_;
    std::vector<double> cumulative_;
    Vec3 t1_{1, 0, 0}, t2_{0, 1, 0};
};

/// Where the ray x + s ω (s > 0) meets the light's plane; false if it runs parallel or away.
bool hitPlane(const AreaLight& light, const Vec3& m, const Vec3& x, const Vec3& omega, Point3& y) {
    const double denom = glm::dot(m, omega);
    if (denom == 0) return false;
    const double s = glm::dot(m, light.center - x) / denom;
    if (!(s > 0)) return false;
    y = x + s * omega;
    return true;
}

AreaSample directionSample(const AreaLight& light, const Vec3& m, const Vec3& x, const Vec3& omega, double weight,
                           bool emits) {
    AreaSample s;
    s.l = omega;
    Point3 y;
    if (!hitPlane(light, m, x, omega, y)) {
        s.status = AreaSampleStatus::MissedLight;
        s.y = x + omega;
        return s;
    }
    s.y = y;
    s.distance = glm::length(y - x);
    if (light.shape == AreaShape::Disk && glm::length(y - light.center) > light.radius) {
        s.status = AreaSampleStatus::MissedLight;
        return s;
    }
    if (!emits) {
        s.status = AreaSampleStatus::BackOfLight;
        return s;
    }
    s.weight = weight;
    return s;
}

/// The k × k strata of the light's area, each with its sample at (i + nextJitter(), j + nextJitter()) / k.
template <class NextJitter>
std::vector<AreaSample> strataSamples(const AreaLight& light, const Vec3& x, int k, NextJitter nextJitter) {
    std::vector<AreaSample> samples;
    const double area = light.area();
    const AreaPointMap pointOnLight(light);
    const Vec3 m = light.normal();
    samples.reserve(std::size_t(k) * std::size_t(k));
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            const double u1 = (i + nextJitter()) / k, u2 = (j + nextJitter()) / k;
            samples.push_back(areaSample(light, m, x, pointOnLight(u1, u2), area, k * k));
        }
    return samples;
}

std::vector<AreaSample> solidAngleSamples(const AreaLight& light, const Vec3& x, int count, SampleSequence& random) {
    std::vector<AreaSample> samples;
    samples.reserve(std::size_t(count));
    const bool emits = seesEmittingSide(light, x);
    const Vec3 m = light.normal();
    if (light.shape == AreaShape::Disk) {
        // The disk's solid angle is a spherical ellipse; we sample the circumscribing cone of its
        // bounding sphere uniformly and let the directions that miss the disk weigh 0 (still unbiased).
        const Vec3 toCenter = light.center - x;
        const double d = glm::length(toCenter);
        Vec3 axis;
        double cosMax;
        if (d > light.radius) {
            axis = toCenter / d;
            cosMax = std::sqrt(std::max(0.0, 1 - (light.radius / d) * (light.radius / d)));
        } else {  // x inside the bounding sphere: the hemisphere on the disk's side of x
            const double side = glm::dot(light.normal(), toCenter);
            axis = side >= 0 ? light.normal() : -light.normal();
            cosMax = 0;
        }
        const double coneSolidAngle = 2 * kPi * (1 - cosMax);
        const Vec3 t1 = anyPerpendicular(axis), t2 = glm::cross(axis, t1);
        for (int k = 0; k < count; ++k) {
            const double cosTheta = 1 - random.next() * (1 - cosMax), phi = 2 * kPi * random.next();
            const double sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
            const Vec3 omega = cosTheta * axis + sinTheta * (std::cos(phi) * t1 + std::sin(phi) * t2);
            samples.push_back(directionSample(light, m, x, omega, coneSolidAngle / count, emits));
        }
        return samples;
    }
    // Polygons: the fan of spherical triangles (corner 0, i, i + 1), one chosen by its solid angle.
    std::vector<Vec3> p = light.corners();
    for (Vec3& v : p) v = glm::normalize(v - x);
    std::vector<SphericalTriangle> triangles;
    std::vector<double> cumulative;
    double total = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        triangles.emplace_back(p[0], p[i], p[i + 1]);
        total += polygonSolidAngle({p[0], p[i], p[i + 1]});  // Van Oosterom–Strackee: accurate for small ones
        cumulative.push_back(total);
    }
    for (int k = 0; k < count; ++k) {
        double u1 = random.next();
        const double u2 = random.next();
        const std::size_t tri = choosePart(cumulative, u1);
        samples.push_back(directionSample(light, m, x, triangles[tri].sample(u1, u2), total / count, emits));
    }
    return samples;
}

}  // namespace

double AreaSample::diffuseWeight(const Vec3& n) const { return weight * std::max(0.0, glm::dot(n, l)); }

Point3 pointOnAreaLight(const AreaLight& light, double u1, double u2) { return AreaPointMap(light)(u1, u2); }

std::vector<AreaSample> sampleAreaLight(const AreaLight& light, const Vec3& x, AreaEstimator estimator, int count,
                                        std::uint64_t seed) {
    count = std::max(1, count);
    // A polygon needs 3 vertices to have an area (the scene reader ensures it; code building lights may not).
    if (light.shape == AreaShape::Polygon && light.polygonOffsets.size() < 3) return {};
    SampleSequence random(seed);
    switch (estimator) {
        case AreaEstimator::ClosedForm:  // not a sampler: the shading path never asks; give the stratified set
        case AreaEstimator::Stratified: {
            const int k = int(std::ceil(std::sqrt(double(count)) - 1e-9));
            return strataSamples(light, x, k, [&] { return random.next(); });
        }
        case AreaEstimator::UniformArea: {
            std::vector<AreaSample> samples;
            const double area = light.area();
            const AreaPointMap pointOnLight(light);
            const Vec3 m = light.normal();
            samples.reserve(std::size_t(count));
            for (int i = 0; i < count; ++i) {
                const double u1 = random.next(), u2 = random.next();
                samples.push_back(areaSample(light, m, x, pointOnLight(u1, u2), area, count));
            }
            return samples;
        }
        case AreaEstimator::SolidAngle: return solidAngleSamples(light, x, count, random);
    }
    return {};
}

std::vector<AreaSample> stratifiedSamples(const AreaLight& light, const Vec3& x, int k,
                                          const std::vector<double>& jitter) {
    if (k < 1 || jitter.size() < 2 * std::size_t(k) * std::size_t(k)) return {};
    if (light.shape == AreaShape::Polygon && light.polygonOffsets.size() < 3) return {};
    std::size_t next = 0;
    return strataSamples(light, x, k, [&] { return jitter[next++]; });
}

double estimateProjectedSolidAngle(const std::vector<AreaSample>& samples, const Vec3& n) {
    double sum = 0;
    for (const auto& s : samples) sum += s.diffuseWeight(n);
    return sum;
}

AreaEstimator samplingEstimatorOf(const AreaLight& light) {
    return light.diffuseEstimator != AreaEstimator::ClosedForm ? light.diffuseEstimator : light.specularEstimator;
}

std::vector<AreaSample> areaLightSamplePoints(const AreaLight& light, const Vec3& x) {
    return sampleAreaLight(light, x, samplingEstimatorOf(light), light.samples, 0);
}

}  // namespace lightlab
