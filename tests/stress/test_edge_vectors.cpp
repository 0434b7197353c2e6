// Edge behaviour of the vectors of the model (docs/numerics.md, "Edge cases: vectors"), in float and
// double: zero, near-zero, subnormal, huge and unnormalised normals and directions; l opposite e;
// grazing light and view; the viewer behind the surface; angles near 0° and 180°.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

#include "lightlab/lighting_terms.hpp"
#include "lightlab/shade_json.hpp"
#include "stress_support.hpp"

using namespace stress;

namespace {

/// A light at 50° from +z in the x-z plane, the eye at −30° in the same plane: a specular highlight
/// of moderate size, so that every term is non-zero.
Scene standardScene(LightingModel model) {
    return sceneWith({directional(Vec3(std::sin(0.87), 0, std::cos(0.87)), {0.9, 0.8, 0.7})}, model);
}
const Vec3 kEye(-std::sin(0.5), 0, std::cos(0.5));

/// The same scale factors for every component of the normal, in the precision Real.
template <class Real> std::vector<Real> scales() {
    if constexpr (std::is_same_v<Real, float>)
        return {1.0f, 7.0f, 1e-20f, 1e-30f, 1e30f, 1e38f, std::numeric_limits<float>::denorm_min() * 1e3f};
    else
        return {1.0, 7.0, 1e-20, 1e-300, 1e30, 1e300, std::numeric_limits<double>::denorm_min() * 1e3};
}

}  // namespace

TEMPLATE_TEST_CASE("a normal of any non-zero length shades like the unit normal", "[stress][edge][normal]", float,
                   double) {
    using Real = TestType;
    for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
        const Scene scene = standardScene(model);
        const Material m = material();
        const Vec3T<Real> unitN(0, 0, 1);
        const auto reference =
            shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, unitN, m}, Vec3T<Real>(kEye));
        for (Real s : scales<Real>()) {
            INFO("model " << toString(model) << ", normal (0, 0, " << s << ")");
            const auto r =
                shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, unitN * s, m}, Vec3T<Real>(kEye));
            CHECK(firstNonFinite(r) == "");
            CHECK(r.n == unitN);  // an axis direction normalises exactly, whatever its length
            CHECK(r.total == reference.total);
        }
        // A general direction: subnormal and huge components normalise to the same unit vector (to rounding).
        const Vec3T<Real> dir = glm::normalize(Vec3T<Real>(1, 2, 3));
        const auto general = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, dir, m}, Vec3T<Real>(kEye));
        for (Real s : scales<Real>()) {
            INFO("normal (1, 2, 3) * " << s);
            const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, Vec3T<Real>(1, 2, 3) * s, m},
                                                 Vec3T<Real>(kEye));
            CHECK(firstNonFinite(r) == "");
            // Subnormal components carry fewer digits: 1e3 · denorm_min has about 10 bits.
            const double tolerance =
                s < std::numeric_limits<Real>::min() ? 1e-2 : 8 * std::numeric_limits<Real>::epsilon();
            CHECK(glm::length(Vec3(r.n) - Vec3(dir)) < tolerance);
            for (int c = 0; c < 3; ++c) CHECK(relativeError(r.total[c], general.total[c]) < 20 * tolerance);
        }
    }
}

TEMPLATE_TEST_CASE("a normal without direction is refused, not shaded as NaN", "[stress][edge][normal]", float,
                   double) {
    using Real = TestType;
    const Scene scene = standardScene(LightingModel::Phong);
    const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
    for (const Vec3T<Real>& n : {Vec3T<Real>(0, 0, 0), Vec3T<Real>(nan, 0, 1), Vec3T<Real>(0, nan, 1),
                                 Vec3T<Real>(0, 0, inf), Vec3T<Real>(1, 0, -inf)}) {
        INFO("normal (" << n.x << ", " << n.y << ", " << n.z << ")");
        CHECK_THROWS_AS(shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, n, material()}, Vec3T<Real>(kEye)),
                        std::invalid_argument);
    }
}

TEMPLATE_TEST_CASE("tryNormalize: every finite non-zero vector has a unit direction, anything else none",
                   "[stress][edge][normalize]", float, double) {
    using Real = TestType;
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    // An unguarded normalize (v / sqrt(v·v)) fails on all of these: v·v underflows to 0 or overflows to ∞.
    for (Real s : scales<Real>()) {
        const auto u = tryNormalize(Vec3T<Real>(3, -4, 12) * (s / 13));  // components within s
        REQUIRE(u);
        CHECK(std::abs(glm::length(*u) - Real(1)) <= 4 * std::numeric_limits<Real>::epsilon());
        if (s >= std::numeric_limits<Real>::min())
            CHECK(std::abs(u->z - Real(12.0 / 13.0)) <= 4 * std::numeric_limits<Real>::epsilon());
    }
    CHECK_FALSE(tryNormalize(Vec3T<Real>(0, 0, 0)));
    CHECK_FALSE(tryNormalize(Vec3T<Real>(1, nan, 0)));  // a NaN that std::max would skip
    CHECK_FALSE(tryNormalize(Vec3T<Real>(0, 0, nan)));
    CHECK_FALSE(tryNormalize(Vec3T<Real>(std::numeric_limits<Real>::infinity(), 0, 0)));
    // scaledLength: glm::length squares and overflows (float: 2e19) or underflows (float: 1e-23).
    CHECK(scaledLength(Vec3T<Real>(3, 4, 0) * Real(1e19)) == Approx(5e19).epsilon(1e-6));
    CHECK(scaledLength(Vec3T<Real>(3, 4, 0) * Real(1e-23)) == Approx(5e-23).epsilon(1e-6));
    CHECK(scaledLength(Vec3T<Real>(0, 0, 0)) == Real(0));
    // anyPerpendicular of something that is no direction: a unit vector, not NaN.
    CHECK(glm::length(anyPerpendicular(Vec3T<Real>(0, 0, 0))) == Approx(1.0));
}

TEMPLATE_TEST_CASE("light direction and eye of any length: directional light, explicit eye",
                   "[stress][edge][direction]", float, double) {
    using Real = TestType;
    const Material m = material();
    const Vec3 towardLight = glm::normalize(Vec3(1, 1, 2));
    const Scene unitScene = sceneWith({directional(towardLight)}, LightingModel::Phong);
    const auto reference =
        shadeExplainedWithEye(unitScene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(kEye));
    for (double s : {7.0, 1e-20, 1e-30, 1e30, 1e-300, 1e300}) {
        INFO("direction scaled by " << s);
        // A light direction set in code (scene files store it unit) is normalised at the point of use.
        const Scene scaled = sceneWith({directional(towardLight * s)}, LightingModel::Phong);
        const auto r = shadeExplainedWithEye(scaled, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(kEye));
        if (std::is_same_v<Real, float> && (s > 3e38 || s < 1e-45)) {
            // Out of float's range: the direction converts to ∞ or 0, which has no direction; the fallback +z is used.
            CHECK(firstNonFinite(r) == "");
            continue;
        }
        CHECK(firstNonFinite(r) == "");
        for (int c = 0; c < 3; ++c)
            CHECK(relativeError(r.total[c], reference.total[c]) < 1e3 * std::numeric_limits<Real>::epsilon());
        // The eye given as a vector of any length.
        const auto re =
            shadeExplainedWithEye(unitScene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(Vec3(kEye) * s));
        CHECK(firstNonFinite(re) == "");
        for (int c = 0; c < 3; ++c)
            CHECK(relativeError(re.total[c], reference.total[c]) < 1e3 * std::numeric_limits<Real>::epsilon());
    }
    // A zero eye vector: e falls back to n (documented), and a zero light direction to +z.
    const auto zeroEye =
        shadeExplainedWithEye(unitScene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0, 0, 0));
    CHECK(zeroEye.e == Vec3T<Real>(0, 0, 1));
    const Scene zeroLight = sceneWith({directional(Vec3(0, 0, 0))}, LightingModel::Phong);
    const auto zl = shadeExplainedWithEye(zeroLight, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(kEye));
    CHECK(zl.lights[0].l == Vec3T<Real>(0, 0, 1));
    CHECK(firstNonFinite(zl) == "");
}

TEMPLATE_TEST_CASE("l exactly and nearly opposite e: the half vector takes its documented limit",
                   "[stress][edge][half-vector]", float, double) {
    using Real = TestType;
    const Vec3T<Real> n(0, 0, 1);
    const Vec3T<Real> l = glm::normalize(Vec3T<Real>(1, 0, 1));
    // Exactly opposite: h is the unit vector perpendicular to l closest to n: (−1, 0, 1)/√2, n·h = 1/√2.
    const Vec3T<Real> h = halfVector(l, -l, n);
    CHECK(std::abs(glm::length(h) - 1) < 4 * std::numeric_limits<Real>::epsilon());
    CHECK(std::abs(glm::dot(h, l)) < 4 * std::numeric_limits<Real>::epsilon());
    CHECK(glm::dot(n, h) == Approx(std::sqrt(0.5)).epsilon(1e-6));
    // n parallel to l as well: any perpendicular, still unit.
    const Vec3T<Real> h2 = halfVector(n, -n, n);
    CHECK(std::abs(glm::length(h2) - 1) < 4 * std::numeric_limits<Real>::epsilon());
    CHECK(std::abs(glm::dot(h2, n)) < 4 * std::numeric_limits<Real>::epsilon());
    // Nearly opposite, from either side: h stays unit and finite; through the whole explained path too.
    const Scene scene = sceneWith({directional(Vec3(l))}, LightingModel::BlinnPhong);
    for (Real tilt : {Real(0), Real(1e-7), Real(-1e-7), Real(1e-4), Real(1e-3)}) {
        const Vec3T<Real> e = -l + Vec3T<Real>(0, tilt, 0);
        const Vec3T<Real> hn = halfVector(l, glm::normalize(e), n);
        CHECK(std::abs(glm::length(hn) - 1) < 8 * std::numeric_limits<Real>::epsilon());
        const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, n, material()}, e);
        INFO("tilt " << tilt);
        CHECK(firstNonFinite(r) == "");
        CHECK(r.nDotE < 0);  // e opposite a light in front: the viewer is behind the surface
    }
}

TEMPLATE_TEST_CASE("grazing light and view: n·l and r·e within 1e-7 of 0", "[stress][edge][grazing]", float, double) {
    using Real = TestType;
    const Material m = material({1, 1, 1}, {1, 1, 1}, 1);
    for (double g : {1e-7, 5e-8, 0.0, -5e-8, -1e-7}) {
        // l at angle asin(g) above the tangent plane (exactly representable g via the z component).
        const Vec3 l(std::sqrt(1 - g * g), 0, g);
        const Scene scene = sceneWith({directional(l)}, LightingModel::Phong, {0, 0, 0});
        const auto r = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m},
                                             Vec3T<Real>(-Vec3T<Real>(l.x, 0, -l.z)));
        INFO("n·l = " << g);
        CHECK(firstNonFinite(r) == "");
        // Diffuse is continuous at n·l = 0: never more than |n·l| plus rounding.
        CHECK(r.lights[0].diffuse.r <=
              Real(std::max(0.0, g)) + 4 * std::numeric_limits<Real>::epsilon() * Real(1e-7) + Real(1e-14));
        CHECK(r.lights[0].diffuse.r >= 0);
        // The specular gate [n·l > 0] is the model's one jump: behind (g ≤ 0), nothing at all.
        if (g <= 0) CHECK(r.lights[0].specular.r == 0);
        if (g > 0) CHECK(r.lights[0].specular.r > 0.5);  // e on the mirror direction: (r·e)^1 ≈ 1
    }
    // r·e within 1e-7 of 0 with p = 1: the specular factor is that small, never negative.
    for (double c : {1e-7, 0.0, -1e-7}) {
        // l at 45°, e chosen so that r·e = c exactly enough: r = (−1, 0, 1)/√2.
        const Vec3 l = glm::normalize(Vec3(1, 0, 1));
        const Vec3 r = glm::normalize(Vec3(-1, 0, 1));
        const Vec3 perpendicularToR = glm::normalize(Vec3(1, 0, 1));
        const Vec3 e = std::sqrt(1 - c * c) * perpendicularToR + c * r;
        const Scene scene = sceneWith({directional(l)}, LightingModel::Phong, {0, 0, 0});
        const auto res = shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(e));
        INFO("r·e = " << c);
        CHECK(res.lights[0].specularFactor >= 0);
        CHECK(res.lights[0].specularFactor <= Real(std::max(c, 0.0)) + 8 * std::numeric_limits<Real>::epsilon());
    }
}

TEMPLATE_TEST_CASE("the viewer behind the surface: n·e < 0 is reported, diffuse does not depend on it",
                   "[stress][edge][behind]", float, double) {
    using Real = TestType;
    const Scene scene = sceneWith({directional(Vec3(0.3, 0, 1))}, LightingModel::Phong);
    const Material m = material();
    const auto front =
        shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0.2, 0.1, 1));
    const auto behind =
        shadeExplainedWithEye(scene, SurfacePointT<Real>{{0, 0, 0}, {0, 0, 1}, m}, Vec3T<Real>(0.2, 0.1, -1));
    CHECK(behind.nDotE < 0);
    CHECK(firstNonFinite(behind) == "");
    CHECK(behind.lights[0].diffuse == front.lights[0].diffuse);
    // Phong: r lies in front and e behind, so r·e < 0 here and the specular term is 0.
    CHECK(behind.lights[0].specular.r == 0);
}

TEST_CASE("angles are measured with atan2, accurate near 0° and 180° where acos is not", "[stress][edge][angles]") {
    // acos(cos θ) for θ = 1e-8 rad: cos θ rounds to 1 − 1.1e-16 or to 1, so acos gives 1.49e-8 or 0.
    for (double theta : {1e-8, 1e-6, 1e-3, 0.5, 3.14159}) {
        const Vec3 a(1, 0, 0), b(std::cos(theta), std::sin(theta), 0);
        CHECK(angleBetween(a, b) == Approx(theta).epsilon(1e-12));
        // π − θ itself carries π's rounding (1.2e-16 absolute): 5e-11 relative at θ = 3.14159. acos is off by 1e-5 there.
        CHECK(angleBetween(a, -b) == Approx(std::numbers::pi - theta).epsilon(1e-9));
    }
    const glm::vec3 af(1, 0, 0), bf(std::cos(1e-5f), std::sin(1e-5f), 0);
    CHECK(angleBetween(af, bf) == Approx(1e-5).epsilon(1e-5));  // acos in float: 0 (cos rounds to 1)
    // The same through `lightlab shade`'s JSON: a light 1e-6° off the normal has φ = 1e-6°.
    const double phi = 1e-6 * std::numbers::pi / 180;
    const Scene scene = sceneWith({directional(Vec3(std::sin(phi), 0, std::cos(phi)))}, LightingModel::Phong);
    const ShadeResult r =
        shadeExplainedWithEye(scene, SurfacePointT<double>{{0, 0, 0}, {0, 0, 1}, material()}, Vec3(0, 0, 1));
    const auto json = nlohmann::json::parse(shadeResultToJson(scene, r, ShadeOrigin{}));
    CHECK(json["lights"][0]["phi_deg"].get<double>() == Approx(1e-6).epsilon(1e-9));
    // and Θ, the angle between r and e: also 1e-6°
    CHECK(json["lights"][0]["theta_deg"].get<double>() == Approx(1e-6).epsilon(1e-6));
}

TEMPLATE_TEST_CASE("the camera exactly at the shaded point: e is the camera's backward axis", "[stress][edge][eye]",
                   float, double) {
    using Real = TestType;
    Camera camera;
    camera.position = {1, 2, 3};
    camera.target = {1, 2, -5};
    const Vec3T<Real> e = eyeDirection<Real>(camera, Vec3T<Real>(camera.position));
    CHECK(e == Vec3T<Real>(0, 0, 1));
    CHECK(isFinite(e));
}
