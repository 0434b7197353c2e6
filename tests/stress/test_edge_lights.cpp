// Edge behaviour of the lights and exponents (docs/numerics.md, "Edge cases: lights"), in float and
// double: a light on the shaded point, the spot's cone edge, cutoffs 0°, 90°, 180°, exponents 0 to 1e9,
// attenuation with kc = kl = kq = 0, intensities 0 and 1e30, lights very far away.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "lightlab/lighting_terms.hpp"
#include "lightlab/scene_io.hpp"
#include "stress_support.hpp"

using namespace stress;

namespace {
template <class Real> constexpr double eps() { return std::numeric_limits<Real>::epsilon(); }

/// A point at angle α (radians) from the spot axis (0, 0, −1), 5 units from the light at the origin.
Vec3 pointAtConeAngle(double alpha) { return 5.0 * Vec3(std::sin(alpha), 0, -std::cos(alpha)); }

std::string inputErrorField(const std::string& json) {
    try {
        parseScene(json, "edge.json");
    } catch (const InputError& e) {
        return e.field();
    }
    return "(accepted)";
}
}  // namespace

TEMPLATE_TEST_CASE("a light exactly on the shaded point (d = 0) delivers nothing and says why", "[stress][edge][d0]",
                   float, double) {
    using Real = TestType;
    const Material m = material();
    for (const Light& light : {point({0, 0, 0}, {1, 1, 1}, {0, 0, 1}), spot({0, 0, 0}, {0, 0, -1}, 30, 2)}) {
        const Scene scene = sceneWith({light});
        const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0, 0, 1));
        CHECK(firstNonFinite(r) == "");
        CHECK(r.lights[0].skipped() == SkipReason::LightAtSurfacePoint);
        CHECK(isBlack(r.lights[0].diffuse));
        CHECK(isBlack(r.lights[0].specular));
        CHECK(r.total == r.ambient);
    }
    // 1e-30 away: a direction exists, and the distance is not lost to underflow (glm::length gives 0 in float).
    const Scene near = sceneWith({point({0, 0, 1e-30})});
    const auto r = shadeExplainedWithEye(near, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0, 0, 1));
    CHECK(r.lights[0].skipped() == SkipReason::None);
    CHECK(r.lights[0].distance == Approx(1e-30).epsilon(1e-6));
    CHECK(r.lights[0].l == Vec3T<Real>(0, 0, 1));
}

TEMPLATE_TEST_CASE("a light very far away: finite distance, no NaN from the attenuation", "[stress][edge][far]", float,
                   double) {
    using Real = TestType;
    // Beyond sqrt(max) the squared length overflows: 1.8e19 in float, 1.3e154 in double.
    const double far = std::is_same_v<Real, float> ? 1e20 : 1e200;
    const Material m = material();
    const Scene plain = sceneWith({point({far, 0, far})});
    const auto r = shadeExplainedWithEye(plain, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(r) == "");
    CHECK(r.lights[0].distance == Approx(far * std::sqrt(2.0)).epsilon(1e-6));
    CHECK(r.lights[0].attenuation == 1);  // [1, 0, 0]: 0 · ∞ must not make it NaN
    CHECK(r.lights[0].diffuse.r == Approx(0.7 * std::sqrt(0.5)).epsilon(1e-5));
    const Scene attenuated = sceneWith({point({far, 0, far}, {1, 1, 1}, {1, 0, 1})});
    const auto ra =
        shadeExplainedWithEye(attenuated, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(ra) == "");
    CHECK(ra.lights[0].attenuation <= Real(1e-30));  // 1 / (1 + d²): 0 or a tiny number, never NaN
}

TEMPLATE_TEST_CASE("the spot's cone edge is resolved in float and double, even for a 0.01° cone",
                   "[stress][edge][spot]", float, double) {
    using Real = TestType;
    const Material m = material({1, 1, 1}, {0, 0, 0}, 1);
    // 1e-6 rad either side of Θ: float's directions carry about 6e-8 rad of rounding, so the side is
    // certain. With cosines (cos α < cos Θ) float cannot do this for small Θ: cos 0.01° = 1 − 1.5e-8
    // rounds to 1 and the cone vanishes (docs/numerics.md, "Spot cone").
    for (double cutoffDeg : {0.01, 0.5, 1.0, 30.0, 89.99, 90.0, 135.0, 179.9}) {
        const double theta = cutoffDeg * std::numbers::pi / 180;
        for (double delta : {-1e-6, 1e-6}) {
            const Scene scene =
                sceneWith({spot({0, 0, 0}, {0, 0, -1}, cutoffDeg, 2)}, LightingModel::Lambert, {0, 0, 0});
            const Vec3 x = pointAtConeAngle(theta + delta);
            const Vec3 n = -glm::normalize(x);  // facing the light
            const auto r = shadeExplainedWithEye(
                scene, SurfacePointT<Real>{glm::vec<3, Real>(x), glm::vec<3, Real>(n), m}, Vec3T<Real>(n));
            INFO("cutoff " << cutoffDeg << "°, " << (delta < 0 ? "inside" : "outside") << " by 1e-6 rad");
            CHECK(firstNonFinite(r) == "");
            if (delta < 0) {
                // Inside: not skipped for the cone (beyond 90° cos^2 α of a negative cosine is 0: "zero intensity").
                CHECK(r.lights[0].skippedDiffuse != SkipReason::OutsideSpotCone);
                const double expected = std::pow(std::max(0.0, std::cos(theta + delta)), 2);
                // margin: near 90° cos α is small and float's dot product carries an absolute error of ~ε
                CHECK(r.lights[0].spot == Approx(expected).epsilon(1e-5).margin(1e-9));
            } else {
                CHECK(r.lights[0].skippedDiffuse == SkipReason::OutsideSpotCone);
                CHECK(r.lights[0].spot == 0);
            }
        }
    }
}

TEMPLATE_TEST_CASE("cutoff 0° (code only: files reject it), 90° and 180°", "[stress][edge][spot]", float, double) {
    using Real = TestType;
    const Material m = material({1, 1, 1}, {0, 0, 0}, 1);
    auto spotAt = [&](double cutoffDeg, double exponent, double alpha) {
        const Scene scene =
            sceneWith({spot({0, 0, 0}, {0, 0, -1}, cutoffDeg, exponent)}, LightingModel::Lambert, {0, 0, 0});
        const Vec3 x = pointAtConeAngle(alpha);
        return shadeExplainedWithEye(scene, SurfacePointT<Real>{glm::vec<3, Real>(x), glm::vec<3, Real>(-x), m},
                                     Vec3T<Real>(-x))
            .lights[0];
    };
    // 0°: only the axis itself is lit (a set of measure zero: effectively off).
    CHECK(spotAt(0, 0, 0).spot == 1);
    CHECK(spotAt(0, 0, 1e-6).spot == 0);
    // 90°: the half space in front of the spot.
    CHECK(spotAt(90, 0, std::numbers::pi / 2 - 1e-6).spot == 1);
    CHECK(spotAt(90, 0, std::numbers::pi / 2 + 1e-6).spot == 0);
    // 180°: every direction, even straight behind; with exponent 0 it is a point light.
    CHECK(spotAt(180, 0, std::numbers::pi).spot == 1);
    CHECK(spotAt(180, 0, 2.0).spot == 1);
    CHECK(spotAt(180, 2, 2.0).spot == 0);  // max(0, cos α)^2 with cos α < 0
    // Out of range in code: above 180° counts as 180°, below 0° as 0°.
    CHECK(spotAt(270, 0, 2.0).spot == 1);
    CHECK(spotAt(-30, 0, 0.1).spot == 0);
    // Scene files: (0°, 180°].
    const std::string pre = R"({"lights": [{"type": "spot", "position": [0, 0, 0], "axis": [0, 0, -1], "cutoff_deg": )";
    CHECK(inputErrorField(pre + "0}]}") == "lights[0].cutoff_deg");
    CHECK(inputErrorField(pre + "180.0001}]}") == "lights[0].cutoff_deg");
    CHECK(inputErrorField(pre + "180}]}") == "(accepted)");
    CHECK(inputErrorField(pre + "1e-9}]}") == "(accepted)");
}

TEMPLATE_TEST_CASE("exponents 0, 1e-6, 1, 1e4, 1e6 for p, q and the spot's n", "[stress][edge][exponent]", float,
                   double) {
    using Real = TestType;
    const Vec3T<Real> n(0, 0, 1);
    const Vec3 l = glm::normalize(Vec3(1, 0, 1));
    const Vec3 mirror = glm::normalize(Vec3(-1, 0, 1));
    auto specularFactorAt = [&](LightingModel model, double p, const Vec3& e) {
        const Scene scene = sceneWith({directional(l)}, model);
        return shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, n, material({1, 1, 1}, {1, 1, 1}, p)},
                                     Vec3T<Real>(e))
            .lights[0]
            .specularFactor;
    };
    const Vec3 awayFromMirror = glm::normalize(Vec3(1, 0, -0.2));  // r·e < 0
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        INFO(toString(model));
        // p = 0: 0^0 = 1 and x^0 = 1: full specular wherever the light is in front, even for r·e < 0.
        CHECK(specularFactorAt(model, 0, awayFromMirror) == 1);
        CHECK(specularFactorAt(model, 0, mirror) == 1);
        // p = 1e-6: x^1e-6 ≈ 1 for any x > 0, and 0 at x ≤ 0 (a sharp but documented step).
        CHECK(specularFactorAt(model, 1e-6, mirror) == Approx(1.0).epsilon(1e-6));
        // p = 1: the cosine itself (Phong: r·e; e at 60° from r gives 1/2).
        if (model == LightingModel::Phong) {
            const double a15 = 15 * std::numbers::pi / 180;  // the mirror direction is at −45° from n: 60° apart
            const Vec3 e60(std::sin(a15), 0, std::cos(a15));
            CHECK(specularFactorAt(model, 1, e60) == Approx(0.5).epsilon(1e-6));
            CHECK(specularFactorAt(model, 1e-6, awayFromMirror) == 0);
        }
        // Large p at the peak: exactly 1 (never above: 1 + ε to the power 1e9 would be e^60 or ∞).
        for (double p : {1e4, 1e6, 1e9}) CHECK(specularFactorAt(model, p, mirror) <= 1);
    }
}

TEMPLATE_TEST_CASE("large exponents stay accurate near the peak: powers from chords, not from 1 − cos",
                   "[stress][edge][exponent][accuracy]", float, double) {
    using Real = TestType;
    // cos^p θ near θ = 0 from the dot product has a relative error of p · ε (6% at p = 1e6 in float);
    // from the chord it is about sqrt(2p) · ε. The bound below holds for the chord form with a margin
    // and fails for the dot-product form (docs/numerics.md, "Exponents").
    const double bound = std::is_same_v<Real, float> ? 2e-3 : 1e-9;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const Vec3 n(0, 0, 1);
    double worst = 0;
    for (double p : {1e4, 1e6}) {
        for (int k = 0; k < 40; ++k) {
            const Vec3 l = glm::normalize(Vec3(u(rng) - 0.5, u(rng) - 0.5, 1));
            const Vec3 mirror = 2 * glm::dot(n, l) * n - l;
            const double theta = 2 * u(rng) / std::sqrt(p);  // where cos^p θ is between e^-2 and 1
            const Vec3 side = glm::normalize(glm::cross(mirror, Vec3(u(rng), u(rng), u(rng))));
            const Vec3 e = std::cos(theta) * mirror + std::sin(theta) * side;
            // Inputs rounded to Real, then the reference in long double from the same rounded inputs.
            const Vec3T<Real> lr(l), er(e), nr(n);
            const Scene scene = sceneWith({directional(Vec3(lr))}, LightingModel::Phong);
            const auto got =
                shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, nr, material({1, 1, 1}, {1, 1, 1}, p)}, er);
            using LD = long double;
            const LD lx = LD(lr.x), ly = LD(lr.y), lz = LD(lr.z), ll = std::sqrt(lx * lx + ly * ly + lz * lz);
            const LD ex = LD(er.x), ey = LD(er.y), ez = LD(er.z), el = std::sqrt(ex * ex + ey * ey + ez * ez);
            const LD nl = lz / ll;
            const LD rx = -lx / ll, ry = -ly / ll, rz = 2 * nl - lz / ll;
            const LD re = (rx * ex + ry * ey + rz * ez) / el;
            const double want = double(std::pow(re, LD(p)));
            const double rel = relativeError(got.lights[0].specularFactor, want);
            worst = std::max(worst, rel);
            INFO("p = " << p << ", theta = " << theta << ": got " << got.lights[0].specularFactor << ", want " << want);
            CHECK(rel < bound);
        }
    }
    // The spot's cos^n α the same way.
    for (double exponent : {1e4, 1e6}) {
        for (int k = 0; k < 40; ++k) {
            const double alpha = 2 * u(rng) / std::sqrt(exponent);
            const Vec3 x =
                5.0 * Vec3(std::sin(alpha) * std::cos(7.0 * k), std::sin(alpha) * std::sin(7.0 * k), -std::cos(alpha));
            const Vec3T<Real> xr(x);
            const Scene scene = sceneWith({spot({0, 0, 0}, {0, 0, -1}, 10, exponent)}, LightingModel::Lambert);
            const auto got = shadeExplainedWithEye(scene, SurfacePointT<Real>{xr, -xr, material()}, Vec3T<Real>(-xr));
            using LD = long double;
            const LD len = std::sqrt(LD(xr.x) * LD(xr.x) + LD(xr.y) * LD(xr.y) + LD(xr.z) * LD(xr.z));
            const double want = double(std::pow(-LD(xr.z) / len, LD(exponent)));
            INFO("n = " << exponent << ", alpha = " << alpha);
            CHECK(relativeError(got.lights[0].spot, want) < bound);
        }
    }
    WARN("worst relative error of the specular power: " << worst);
}

TEMPLATE_TEST_CASE("attenuation kc = kl = kq = 0 and negative coefficients (code only) are capped, files reject them",
                   "[stress][edge][attenuation]", float, double) {
    using Real = TestType;
    // The limit of 1 / (kc + kl d + kq d²) as the denominator goes to 0 is +∞; core caps at 1e30.
    for (const Attenuation& a :
         {Attenuation{0, 0, 0}, Attenuation{-1, 0, 0}, Attenuation{0, -1, 0}, Attenuation{0, 0, 1}}) {
        CHECK(attenuationFactor<Real>(a, Real(0)) == Approx(1e30).epsilon(1e-7));
        const Scene scene = sceneWith({point({0, 0, 1}, {1, 1, 1}, a)});
        const auto r =
            shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, material()}, Vec3T<Real>(0, 0, 1));
        CHECK(firstNonFinite(r) == "");
    }
    CHECK(attenuationFactor<Real>(Attenuation{0, 0, 1}, Real(1e-20)) == Approx(1e30).epsilon(1e-7));  // 1/d² capped
    CHECK(attenuationFactor<Real>(Attenuation{0, 0, 1}, Real(2)) == Real(0.25));
    CHECK(attenuationFactor<Real>(Attenuation{1, 0, 0}, std::numeric_limits<Real>::infinity()) == 1);
    CHECK(attenuationFactor<Real>(Attenuation{1, 1, 0}, std::numeric_limits<Real>::infinity()) == 0);
    CHECK(inputErrorField(R"({"lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 0]}]})") ==
          "lights[0].attenuation");
    CHECK(inputErrorField(R"({"lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [1, -0.1, 0]}]})") ==
          "lights[0].attenuation");
}

TEMPLATE_TEST_CASE("intensities 0 and 1e30; overflow saturates instead of becoming ∞ or NaN",
                   "[stress][edge][intensity]", float, double) {
    using Real = TestType;
    const Material red = material({1, 0, 0}, {0.5, 0.5, 0.5}, 32);
    // 0: the light says why it adds nothing; the total is the ambient term.
    const Scene dark = sceneWith({point({0, 0, 2}, {0, 0, 0})});
    const auto r0 = shadeExplainedWithEye(dark, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, red}, Vec3T<Real>(0, 0, 1));
    CHECK(r0.lights[0].skipped() == SkipReason::ZeroIntensity);
    CHECK(r0.total == r0.ambient);
    // 1e30 (the largest a file accepts): finite and accurate in both precisions.
    const Scene bright = sceneWith({point({0, 0, 2}, {1e30, 1e30, 1e30})}, LightingModel::BlinnPhong, {0, 0, 0});
    const auto r1 = shadeExplainedWithEye(bright, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, red}, Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(r1) == "");
    CHECK(r1.lights[0].diffuse.r == Approx(1e30).epsilon(1e-6));
    CHECK(r1.lights[0].diffuse.g == 0);
    CHECK(r1.total.g == Approx(0.5e30).epsilon(1e-6));
    // 1e30 with 1/d² at d = 1e-10 (kc = 0): 1e50 exceeds float; it saturates at 3.4e38, and the green
    // channel (r_d = 0) stays 0 instead of ∞ · 0 = NaN.
    const Scene blinding =
        sceneWith({point({0, 0, 1e-10}, {1e30, 1e30, 1e30}, {0, 0, 1})}, LightingModel::BlinnPhong, {0, 0, 0});
    const auto r2 =
        shadeExplainedWithEye(blinding, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, red}, Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(r2) == "");
    CHECK(r2.lights[0].diffuse.g == 0);
    if constexpr (std::is_same_v<Real, float>)
        CHECK(r2.lights[0].diffuse.r == std::numeric_limits<float>::max());
    else
        CHECK(r2.lights[0].diffuse.r == Approx(1e50).epsilon(1e-9));
    // Values beyond any file (code only): 1e300 is ∞ as a float, and still nothing is NaN.
    const Scene beyond =
        sceneWith({directional({0, 0, 1}, {1e300, 0, 1e300})}, LightingModel::Phong, {1e300, 1e300, 0});
    const auto r3 = shadeExplainedWithEye(
        beyond, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, material({1e300, 0, 0}, {1, 1, 1}, 1)}, Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(r3) == "");
    CHECK(r3.displayed == ColorT<Real>(1, 0, 1));
    // Scene files: colour channels up to 1e30.
    CHECK(inputErrorField(R"({"lights": [{"type": "point", "position": [0, 0, 1], "intensity": [1e30, 0, 0]}]})") ==
          "(accepted)");
    CHECK(inputErrorField(R"({"lights": [{"type": "point", "position": [0, 0, 1], "intensity": [1.5e30, 0, 0]}]})") ==
          "lights[0].intensity");
    CHECK(inputErrorField(R"({"ambient": [0, 2e30, 0]})") == "ambient");
}
