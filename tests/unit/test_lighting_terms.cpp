// The lecture's formulas against values derived by hand: Lambert (E11), reflection (E12), Phong (E13),
// the half vector (E14), Blinn-Phong (E15), the spot falloff (E7), powers (E17), attenuation (E6).
// These are the functions the explained path renders with.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "lightlab/lighting_terms.hpp"

using namespace lightlab;

namespace {
double deg(double d) { return d * std::numbers::pi / 180; }
Vec3 inPlane(double angleDeg) { return {std::sin(deg(angleDeg)), 0, std::cos(deg(angleDeg))}; }  // angle from +z
}  // namespace

TEST_CASE("Lambert: the diffuse factor is cos of the angle of incidence, and 0 from behind", "[terms][lambert]") {
    const Vec3 n(0, 0, 1);
    // E11: I = I0 cos θ = I0 n·l; cos 60° = 1/2, cos 25° = 0.906307787, cos 0° = 1
    CHECK(lambertFactor(dot(n, inPlane(60))) == Approx(0.5));
    CHECK(lambertFactor(dot(n, inPlane(25))) == Approx(0.9063077870366499));
    CHECK(lambertFactor(dot(n, inPlane(0))) == Approx(1.0));
    // E2, n·l := max(0, n·l): a light 120° off the normal contributes nothing, not −0.5
    CHECK(lambertFactor(dot(n, inPlane(120))) == 0.0);
    CHECK(clampedDot(n, Vec3(0, 0, -1)) == 0.0);
}

TEST_CASE("the reflection vector mirrors l about n and keeps its length", "[terms][reflect]") {
    const Vec3 n(0, 0, 1);
    const Vec3 r = reflectAboutNormal(n, inPlane(60));
    // l at +60° in the x-z plane reflects to −60°: (−sin 60°, 0, cos 60°)
    CHECK(r.x == Approx(-std::sqrt(3.0) / 2));
    CHECK(r.y == Approx(0.0).margin(1e-15));
    CHECK(r.z == Approx(0.5));
    CHECK(length(r) == Approx(1.0));
}

TEST_CASE("Phong specular for the lecture's table: with the eye on the normal, (r·e)^p = cos^p φ", "[terms][phong]") {
    // e = n and l at angle φ from n: r lies at −φ, so the angle between r and e is φ.
    const Vec3 n(0, 0, 1), e(0, 0, 1);
    for (double phi : {60.0, 25.0, 0.0}) {
        const Vec3 l = inPlane(phi);
        const Vec3 r = reflectAboutNormal(n, l);
        const double p = 20;
        CHECK(phongSpecularFactor(dot(n, l), r, e, p) == Approx(std::pow(std::cos(deg(phi)), p)));
    }
    // The eye at +30° and the light at −30°: the mirror direction hits the eye, (r·e)^p = 1.
    const Vec3 eye = inPlane(30), light = inPlane(-30);
    CHECK(phongSpecularFactor(dot(n, light), reflectAboutNormal(n, light), eye, 50.0) == Approx(1.0));
    // Eye at 40°, light at −10°: the angle between r (at +10°) and e is 30°.
    CHECK(phongSpecularFactor(dot(n, inPlane(-10)), reflectAboutNormal(n, inPlane(-10)), inPlane(40), 8.0) ==
          Approx(std::pow(std::cos(deg(30)), 8)));
}

TEST_CASE("Blinn-Phong uses the half vector: (h·n)^q = cos^q of half the angle between l and e", "[terms][blinn]") {
    const Vec3 n(0, 0, 1);
    // E15: I'_spec = r_s I0 cos^q(θ/2), θ the angle between r and e. Eye at 40°, light at −10°:
    // h bisects l and e, at 15° from n.
    const Vec3 l = inPlane(-10), e = inPlane(40);
    const Vec3 h = halfVector(l, e, n);
    CHECK(h.x == Approx(std::sin(deg(15))));
    CHECK(h.z == Approx(std::cos(deg(15))));
    CHECK(blinnPhongSpecularFactor(dot(n, l), n, h, 32.0) == Approx(std::pow(std::cos(deg(15)), 32)));
}

TEST_CASE("no specular from a light behind the surface, whatever the eye sees", "[terms][behind]") {
    const Vec3 n(0, 0, 1);
    const Vec3 l = inPlane(100);  // 10° below the horizon
    const Vec3 e = inPlane(-80);
    // r·e is positive here (r = (−sin 100°, 0, cos 100°)·(−1, 0, 0)-ish), yet the light is behind.
    const Vec3 r = reflectAboutNormal(n, l);
    REQUIRE(dot(r, e) > 0);
    CHECK(phongSpecularFactor(dot(n, l), r, e, 1.0) == 0.0);
    CHECK(blinnPhongSpecularFactor(dot(n, l), n, halfVector(l, e, n), 1.0) == 0.0);
}

TEST_CASE("the half vector of opposite l and e takes the documented limit", "[terms][half-vector]") {
    const Vec3 n(0, 0, 1);
    const Vec3 l = glm::normalize(Vec3(1, 0, 1)), e = -l;
    const Vec3 h = halfVector(l, e, n);
    CHECK(length(h) == Approx(1.0));
    CHECK(dot(h, l) == Approx(0.0).margin(1e-12));  // perpendicular to l ...
    CHECK(dot(h, n) > 0.7);                         // ... and the one closest to n
    CHECK(std::isfinite(h.x));
}

TEST_CASE("exponent 0 means no falloff: 0^0 = 1", "[terms][pow]") {
    const Vec3 n(0, 0, 1);
    // cos 90° = 0: 0^0 = 1, 0^3 = 0; cos 60° = 1/2: (1/2)^2 = 1/4; beyond 90° the clamp gives 0.
    CHECK(cosinePower(n, Vec3(1, 0, 0), 0.0) == 1.0);
    CHECK(cosinePower(n, Vec3(1, 0, 0), 3.0) == 0.0);
    CHECK(cosinePower(n, inPlane(60), 2.0) == Approx(0.25));
    CHECK(cosinePower(n, inPlane(120), 0.0) == 1.0);
    CHECK(cosinePower(n, inPlane(120), 2.0) == 0.0);
    // The Phong factor of a light in front with p = 0 is 1 even where r·e < 0.
    CHECK(phongSpecularFactor(dot(n, inPlane(30)), reflectAboutNormal(n, inPlane(30)), inPlane(80), 0.0) == 1.0);
}

TEST_CASE("spot factor: cos^n inside the cone, 0 outside", "[terms][spot]") {
    // The axis points down (−z); l points from the lit point up toward the light, so α is the
    // angle between the axis and −l.
    const Vec3 axis(0, 0, -1);
    auto towardLight = [](double alphaDeg) { return inPlane(alphaDeg); };  // −l at α from −z
    CHECK(spotFactor(axis, towardLight(20), 30.0, 4.0) == Approx(std::pow(std::cos(deg(20)), 4)));
    CHECK(spotFactor(axis, towardLight(31), 30.0, 4.0) == 0.0);
    CHECK(spotFactor(axis, towardLight(0), 30.0, 0.0) == 1.0);
    CHECK(spotFactor(axis, towardLight(29), 30.0, 0.0) == 1.0);  // n = 0: a hard-edged cone
    // A 180° cone with n = 0 lets every direction through with factor 1 (a point light).
    CHECK(spotFactor(axis, towardLight(180), 180.0, 0.0) == 1.0);
    CHECK(spotFactor(axis, towardLight(90), 180.0, 0.0) == 1.0);
}

TEST_CASE("distance attenuation 1 / (kc + kl d + kq d²)", "[terms][attenuation]") {
    Attenuation a{1.0, 0.2, 0.1};
    CHECK(attenuationFactor(a, 2.0) == Approx(1.0 / (1.0 + 0.4 + 0.4)));
    CHECK(attenuationFactor(Attenuation{}, 123.0) == 1.0);
    Attenuation inverseSquare{0, 0, 1};
    CHECK(attenuationFactor(inverseSquare, 3.0) == Approx(1.0 / 9.0));
    CHECK(std::isfinite(attenuationFactor(inverseSquare, 0.0)));  // capped, never Inf
}
