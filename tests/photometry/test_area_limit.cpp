// The shrinking limit: an area light of radiance L and area A, made small around its centre,
// approaches a point emitter of intensity I(θ') = L·A·cos θ' (θ' from the light's normal) with
// inverse-square falloff — the lecture's spot light with I0 = L·A, exponent n = 1 and cutoff 90°,
// attenuation [0, 0, 1]. What we compare: the diffuse term r_d ∘ Σ f max(0, n·l) of the area light
// (through shadeExplained, closed form and stratified) against that spot light's, at the same x.
// Both radiate the same power: π L A (one-sided Lambertian) = ∫ I0 cos θ' dω over the hemisphere.
// (An isotropic point light of that power would have I = L·A/4 and is NOT the limit.)
#include <cmath>
#include <numbers>

#include "lightlab/photometry/area_irradiance.hpp"
#include "lightlab/shade_explained.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kPi = std::numbers::pi;

namespace {

Scene sceneWith(const LightSource& kind) {
    Scene scene;
    scene.model = LightingModel::Lambert;
    Light light;
    light.name = "l";
    light.source = kind;
    scene.lights.push_back(light);
    return scene;
}

double diffuseRed(const Scene& scene, const Vec3& x, const Vec3& n) {
    SurfacePointT<double> p;
    p.x = x;
    p.n = n;
    p.material.diffuse = {0.5, 0.5, 0.5};
    return shadeExplained(scene, p).lights[0].diffuse.r;
}

AreaLight shape(AreaShape s, double size) {
    AreaLight a;
    a.shape = s;
    a.center = {0.2, 2.0, -0.1};
    a.radiance = {3, 2, 1};
    const Vec3 m = glm::normalize(Vec3(0.3, -1, 0.2));  // facing down, a little tilted
    Vec3 t1 = anyPerpendicular(m), t2 = glm::cross(m, t1);
    switch (s) {
        case AreaShape::Rectangle:
            a.edgeU = size * t1;
            a.edgeV = 0.6 * size * t2;  // cross(u, v) ∥ m
            break;
        case AreaShape::Disk:
            a.diskNormal = m;
            a.radius = size / 2;
            break;
        case AreaShape::Polygon:
            for (int k = 0; k < 6; ++k) {
                const double t = 2 * kPi * k / 6;
                a.polygonOffsets.push_back(0.5 * size * (std::cos(t) * t1 + 0.8 * std::sin(t) * t2));
            }
            break;
    }
    return a;
}

SpotLight limitSpot(const AreaLight& a) {
    SpotLight s;
    s.position = a.center;
    s.axis = a.normal();
    s.cutoffDeg = 90;
    s.exponent = 1;
    s.intensity = a.radiance * a.area();  // I0 = L·A
    s.attenuation = {0, 0, 1};
    return s;
}

}  // namespace

TEST_CASE("a shrinking area light approaches the spot light I(θ') = L·A·cos θ' with error ~ size^2", "[area][limit]") {
    const Vec3 x(0.7, 0, 0.4), n = glm::normalize(Vec3(0.2, 1, -0.3));
    for (AreaShape s : {AreaShape::Rectangle, AreaShape::Disk, AreaShape::Polygon}) {
        for (AreaEstimator e : {AreaEstimator::ClosedForm, AreaEstimator::Stratified}) {
            INFO(toString(s) << ", " << toString(e));
            std::vector<double> errors;
            for (double size : {0.4, 0.2, 0.1, 0.05}) {
                AreaLight a = shape(s, size);
                a.diffuseEstimator = e;
                a.samples = 64;
                const double area = diffuseRed(sceneWith(a), x, n);
                const double point = diffuseRed(sceneWith(limitSpot(a)), x, n);
                REQUIRE(point > 0);
                errors.push_back(std::abs(area / point - 1));
            }
            // Closed form: halving the size quarters the relative error (the next term of the expansion
            // is O(size²/d²): the first-order terms cancel because the light is centred on the spot).
            // Stratified: the samples' centroid sits a fraction of a stratum off the centre, a first-order
            // term: the error at least halves.
            const bool exact = e == AreaEstimator::ClosedForm;
            for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
                CHECK(errors[k] / errors[k + 1] > (exact ? 3.0 : 1.8));
                if (exact) CHECK(errors[k] / errors[k + 1] < 5.0);
            }
            CHECK(errors.back() < (exact ? 1e-3 : 5e-3));
        }
    }
}

TEST_CASE("at a millionth of the distance the closed form and the spot agree to 1e-9", "[area][limit]") {
    const Vec3 x(0.7, 0, 0.4), n = glm::normalize(Vec3(0.2, 1, -0.3));
    for (AreaShape s : {AreaShape::Rectangle, AreaShape::Disk, AreaShape::Polygon}) {
        INFO(toString(s));
        AreaLight a = shape(s, 2e-6);
        a.diffuseEstimator = AreaEstimator::ClosedForm;
        CHECK(diffuseRed(sceneWith(a), x, n) == Approx(diffuseRed(sceneWith(limitSpot(a)), x, n)).epsilon(1e-9));
    }
}

TEST_CASE("the limit spot radiates the area light's power pi L A", "[area][limit]") {
    const AreaLight a = shape(AreaShape::Disk, 0.3);
    const SpotLight spot = limitSpot(a);
    // Power of the spot: ∫ I0 cos θ dω over its hemisphere, by the midpoint rule in θ.
    double power = 0;
    const int steps = 100000;
    for (int k = 0; k < steps; ++k) {
        const double theta = (k + 0.5) * (kPi / 2) / steps;
        power += spot.intensity.r * std::cos(theta) * 2 * kPi * std::sin(theta) * (kPi / 2) / steps;
    }
    CHECK(power == Approx(kPi * a.radiance.r * a.area()).epsilon(1e-8));
    // The area light's power by its own definition: L ∫∫ cos θ' dω dA = π L A; and the closed form
    // agrees: the irradiance it gives on a huge sphere integrates to that power (checked on a
    // hemisphere of receivers at distance 50: E · 2π·50² ≈ π L A for a small light, to 1e-3).
    double flux = 0;
    const double R = 50;
    const int rings = 400;
    for (int k = 0; k < rings; ++k) {
        const double theta = (k + 0.5) * (kPi / 2) / rings;
        const Vec3 dir = std::cos(theta) * a.normal() + std::sin(theta) * anyPerpendicular(a.normal());
        const Vec3 x = a.center + R * dir;
        flux += a.radiance.r * projectedSolidAngle(a, x, -dir) * 2 * kPi * std::sin(theta) * R * R * (kPi / 2) / rings;
    }
    CHECK(flux == Approx(kPi * a.radiance.r * a.area()).epsilon(1e-3));
}
