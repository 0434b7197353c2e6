// The sampling estimators against the closed form: unbiased, converging at the expected rates,
// samples on the light, and deterministic for a given seed.
#include <cmath>
#include <numbers>

#include "lightlab/photometry/area_irradiance.hpp"
#include "lightlab/photometry/area_sampling.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kPi = std::numbers::pi;

namespace {

struct Setup {
    const char* name;
    AreaLight light;
    Vec3 x, n;
};

std::vector<Setup> setups() {
    std::vector<Setup> s;
    AreaLight rect;  // a large panel close above an oblique receiver
    rect.shape = AreaShape::Rectangle;
    rect.center = {0, 0, 1};
    rect.edgeU = {0, 1.5, 0};
    rect.edgeV = {2, 0, 0};
    s.push_back({"rectangle", rect, {0.4, 0.3, 0}, glm::normalize(Vec3(0.3, 0.1, 1))});
    AreaLight d;  // a disk cut by the receiver's horizon
    d.shape = AreaShape::Disk;
    d.center = {0, 0, 1};
    d.diskNormal = glm::normalize(Vec3(0.2, 0, -1));
    d.radius = 0.8;
    s.push_back({"disk", d, {0.5, 0, 0.2}, glm::normalize(Vec3(1, 0.2, 0.6))});
    AreaLight p;  // a pentagon, two-sided, seen from behind
    p.shape = AreaShape::Polygon;
    p.twoSided = true;
    p.center = {0, 0, 1};
    for (int k = 0; k < 5; ++k)
        p.polygonOffsets.push_back(
            {0.6 * std::cos(2 * kPi * k / 5), 0.4 * std::sin(2 * kPi * k / 5), 0.1 * std::cos(2 * kPi * k / 5)});
    s.push_back({"two-sided pentagon", p, {0.2, 0.1, 2.0}, glm::normalize(Vec3(0, 0.2, -1))});
    return s;
}

/// Mean and standard error of the mean of `trials` independent estimates with `count` samples.
void meanAndError(const Setup& s, AreaEstimator e, int count, int trials, double& mean, double& standardError) {
    double sum = 0, sum2 = 0;
    for (int t = 0; t < trials; ++t) {
        const double v =
            estimateProjectedSolidAngle(sampleAreaLight(s.light, s.x, e, count, 1000 + std::uint64_t(t)), s.n);
        sum += v;
        sum2 += v * v;
    }
    mean = sum / trials;
    standardError = std::sqrt(std::max(0.0, sum2 / trials - mean * mean) / (trials - 1));
}

double rmsError(const Setup& s, AreaEstimator e, int count, int trials) {
    const double exact = projectedSolidAngle(s.light, s.x, s.n);
    double sum = 0;
    for (int t = 0; t < trials; ++t) {
        const double v =
            estimateProjectedSolidAngle(sampleAreaLight(s.light, s.x, e, count, 5000 + std::uint64_t(t)), s.n);
        sum += (v - exact) * (v - exact);
    }
    return std::sqrt(sum / trials);
}

constexpr AreaEstimator kSamplers[] = {AreaEstimator::Stratified, AreaEstimator::UniformArea,
                                       AreaEstimator::SolidAngle};

}  // namespace

TEST_CASE("every estimator is unbiased: its mean lies within 4 standard errors of the closed form",
          "[area][sampling]") {
    for (const Setup& s : setups()) {
        const double exact = projectedSolidAngle(s.light, s.x, s.n);
        REQUIRE(exact > 0);
        for (AreaEstimator e : kSamplers) {
            INFO(s.name << ", " << toString(e));
            double mean = 0, error = 0;
            meanAndError(s, e, 16, 2000, mean, error);
            CHECK(std::abs(mean - exact) < 4 * error + 1e-12);
        }
    }
}

TEST_CASE("a high-sample estimate matches the closed form", "[area][sampling]") {
    for (const Setup& s : setups()) {
        const double exact = projectedSolidAngle(s.light, s.x, s.n);
        for (AreaEstimator e : kSamplers) {
            INFO(s.name << ", " << toString(e));
            const double estimate = estimateProjectedSolidAngle(sampleAreaLight(s.light, s.x, e, 1 << 18, 3), s.n);
            // Uniform and solid-angle: standard error ≈ σ/512 (< 0.5 %); stratified far below.
            CHECK(estimate == Approx(exact).epsilon(e == AreaEstimator::Stratified ? 2e-4 : 6e-3));
        }
    }
}

TEST_CASE("independent samples converge like N^-1/2, stratified ones faster", "[area][sampling][convergence]") {
    const Setup s = setups()[0];
    // 16× the samples: the error of an independent-sample estimator drops by √16 = 4.
    for (AreaEstimator e : {AreaEstimator::UniformArea, AreaEstimator::SolidAngle}) {
        INFO(toString(e));
        const double ratio = rmsError(s, e, 64, 400) / rmsError(s, e, 1024, 400);
        CHECK(ratio > 3.2);
        CHECK(ratio < 5.0);
    }
    // Jittered strata of a smooth integrand: N^-1 or better in 2D (16× the samples: ≥ 10× smaller error).
    CHECK(rmsError(s, AreaEstimator::Stratified, 64, 200) / rmsError(s, AreaEstimator::Stratified, 1024, 200) > 10);
    // And at equal N, stratified beats uniform.
    CHECK(rmsError(s, AreaEstimator::Stratified, 256, 200) < rmsError(s, AreaEstimator::UniformArea, 256, 200) / 4);
}

TEST_CASE("solid-angle sampling of a polygon: the weights sum to its solid angle, every sample hits it",
          "[area][sampling]") {
    const Setup s = setups()[0];
    std::vector<Vec3> corners = s.light.corners();
    for (Vec3& c : corners) c -= s.x;
    const double omega = polygonSolidAngle(corners);
    const auto samples = sampleAreaLight(s.light, s.x, AreaEstimator::SolidAngle, 500, 9);
    double sum = 0;
    for (const auto& sample : samples) {
        sum += sample.weight;
        REQUIRE(sample.status == AreaSampleStatus::Emits);
        // On the rectangle: in its plane and within its edges.
        const Vec3 d = sample.y - s.light.center;
        CHECK(std::abs(glm::dot(d, s.light.normal())) < 1e-9);
        CHECK(std::abs(glm::dot(d, glm::normalize(s.light.edgeU))) <= 0.5 * glm::length(s.light.edgeU) + 1e-9);
        CHECK(std::abs(glm::dot(d, glm::normalize(s.light.edgeV))) <= 0.5 * glm::length(s.light.edgeV) + 1e-9);
        CHECK(glm::length(sample.l) == Approx(1.0));
    }
    CHECK(sum == Approx(omega).epsilon(1e-12));
}

TEST_CASE("area samples are uniform over the light: each quarter of a disk gets a quarter", "[area][sampling]") {
    AreaLight d;
    d.shape = AreaShape::Disk;
    d.center = {1, 2, 3};
    d.diskNormal = glm::normalize(Vec3(1, 1, 0));
    d.radius = 2;
    Vec3 t1, t2;
    d.tangents(t1, t2);
    int quarter[4] = {0, 0, 0, 0}, inner = 0;
    const int n = 40000;
    for (const auto& s : sampleAreaLight(d, Vec3(5, 5, 5), AreaEstimator::UniformArea, n, 2)) {
        const Vec3 q = s.y - d.center;
        REQUIRE(glm::length(q) <= d.radius + 1e-9);
        REQUIRE(std::abs(glm::dot(q, d.normal())) < 1e-9);
        quarter[(glm::dot(q, t1) > 0 ? 1 : 0) + (glm::dot(q, t2) > 0 ? 2 : 0)]++;
        if (glm::length(q) < d.radius / 2) ++inner;  // a quarter of the area
    }
    for (int k : quarter) CHECK(std::abs(k - n / 4) < 4 * std::sqrt(n * 0.25 * 0.75));
    CHECK(std::abs(inner - n / 4) < 4 * std::sqrt(n * 0.25 * 0.75));
}

TEST_CASE("stratified sampling rounds N up to k x k and puts one sample in each stratum", "[area][sampling]") {
    AreaLight r;
    r.edgeU = {2, 0, 0};
    r.edgeV = {0, 1, 0};
    const auto samples = sampleAreaLight(r, Vec3(0, 0, -1), AreaEstimator::Stratified, 10, 0);
    REQUIRE(samples.size() == 16);
    std::vector<int> hits(16, 0);
    for (const auto& s : samples) {
        const int i = int((s.y.x + 1) / 2 * 4), j = int((s.y.y + 0.5) * 4);
        REQUIRE(i >= 0);
        REQUIRE(i < 4);
        REQUIRE(j >= 0);
        REQUIRE(j < 4);
        hits[std::size_t(i * 4 + j)]++;
    }
    for (int h : hits) CHECK(h == 1);
}

TEST_CASE("the same seed gives the same samples; another seed other samples", "[area][sampling]") {
    const Setup s = setups()[1];
    const auto a = sampleAreaLight(s.light, s.x, AreaEstimator::UniformArea, 8, 42);
    const auto b = sampleAreaLight(s.light, s.x, AreaEstimator::UniformArea, 8, 42);
    const auto c = sampleAreaLight(s.light, s.x, AreaEstimator::UniformArea, 8, 43);
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].y == b[i].y);
        CHECK(a[i].weight == b[i].weight);
    }
    CHECK(a[0].y != c[0].y);
}

TEST_CASE("samples of a one-sided light seen from behind weigh nothing and say why", "[area][sampling]") {
    AreaLight r;  // front faces +z
    for (AreaEstimator e : kSamplers) {
        for (const auto& s : sampleAreaLight(r, Vec3(0.1, 0, -2), e, 9, 0)) {
            CHECK(s.weight == 0.0);
            CHECK(s.status == AreaSampleStatus::BackOfLight);
        }
    }
    // The disk's bounding-cone directions that miss the disk are marked, with weight 0.
    AreaLight d;
    d.shape = AreaShape::Disk;
    d.diskNormal = {0, 0, 1};
    d.radius = 1;
    int missed = 0;
    for (const auto& s : sampleAreaLight(d, Vec3(3, 0, 0.5), AreaEstimator::SolidAngle, 200, 0)) {
        if (s.status == AreaSampleStatus::MissedLight) {
            ++missed;
            CHECK(s.weight == 0.0);
        }
    }
    CHECK(missed > 0);  // seen obliquely the disk fills only part of its bounding cone
}

TEST_CASE("the lab's sample points for a pixel are the explained path's samples", "[area][sampling][lab]") {
    AreaLight r;
    r.center = {0, 0, 2};
    r.edgeU = {0, 1, 0};
    r.edgeV = {1, 0, 0};
    r.samples = 9;
    r.diffuseEstimator = AreaEstimator::ClosedForm;
    r.specularEstimator = AreaEstimator::SolidAngle;
    CHECK(samplingEstimatorOf(r) == AreaEstimator::SolidAngle);
    const auto points = areaLightSamplePoints(r, Vec3(0.2, 0, 0));
    const auto incidents = sampleIncidents(r, Vec3(0.2, 0, 0));
    REQUIRE(points.size() == 9);
    REQUIRE(incidents.size() == 9);
    for (std::size_t i = 0; i < points.size(); ++i) {
        CHECK(incidents[i].l == points[i].l);
        CHECK(incidents[i].delivered.r == Approx(points[i].weight * r.radiance.r));
    }
}

TEST_CASE("a polygon light without vertices (built in code) adds nothing and does not crash",
          "[area][sampling][degenerate]") {
    AreaLight p;
    p.shape = AreaShape::Polygon;
    for (AreaEstimator e : kSamplers) CHECK(sampleAreaLight(p, Vec3(0, 0, 1), e, 16, 0).empty());
    CHECK(projectedSolidAngle(p, Vec3(0, 0, 1), Vec3(0, 0, -1)) == 0.0);
    CHECK(p.area() == 0.0);
    p.polygonOffsets = {{0, 0, 0}, {1, 0, 0}};  // two vertices: still no area
    CHECK(sampleAreaLight(p, Vec3(0, 0, 1), AreaEstimator::UniformArea, 4, 0).empty());
    CHECK(pointOnAreaLight(p, 0.3, 0.3) == p.center);
}
