// Each light type's closed-form flux (E23, emittedFlux) against a numerical integral of the light's
// own emission: for point, spot and goniometric lights what incidentAt delivers at unit distance
// without attenuation, integrated over the sphere of directions; for area lights the irradiance the
// closed-form diffuse term uses (E22) integrated over a sphere around the light. A directional light
// has no finite flux: emittedFlux says so.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "lightlab/lights/light.hpp"
#include "lightlab/photometry/area_irradiance.hpp"

using namespace lightlab;

namespace {

constexpr double kPi = std::numbers::pi;

/// A direction from (u = cos θ, φ) about the z axis.
Vec3 direction(double u, double phi) {
    const double s = std::sqrt(std::max(0.0, 1 - u * u));
    return {s * std::cos(phi), s * std::sin(phi), u};
}

/// ∫ delivered(position + ω) dω over the unit sphere, by the midpoint rule in (cos θ, φ), where
/// dω = d(cos θ) dφ. The grid is about z, so a light whose axis is not z is not aligned with it.
template <class L> Color integrateEmission(const L& light, const Point3& position, int nU, int nPhi) {
    Color sum(0, 0, 0);
    for (int i = 0; i < nU; ++i) {
        const double u = -1 + (i + 0.5) * 2.0 / nU;
        for (int j = 0; j < nPhi; ++j) {
            const Vec3 w = direction(u, (j + 0.5) * 2 * kPi / nPhi);
            sum += incidentAt<double>(light, position + w).delivered;
        }
    }
    return sum * (2.0 / nU) * (2 * kPi / nPhi);
}

/// Φ = ∮ E dA over a sphere of radius R around the light's centre, with E = L · (projected solid
/// angle) on the inner side (every ray from the light leaves the sphere once).
Color integrateIrradiance(const AreaLight& light, double R, int nU, int nPhi) {
    double sum = 0;
    for (int i = 0; i < nU; ++i) {
        const double u = -1 + (i + 0.5) * 2.0 / nU;
        for (int j = 0; j < nPhi; ++j) {
            const Vec3 w = direction(u, (j + 0.5) * 2 * kPi / nPhi);
            sum += projectedSolidAngle(light, light.center + R * w, -w);
        }
    }
    return light.radiance * (sum * R * R * (2.0 / nU) * (2 * kPi / nPhi));
}

void checkClose(const Color& closedForm, const Color& integral, double relative) {
    for (int c = 0; c < 3; ++c) CHECK(integral[c] == Approx(closedForm[c]).epsilon(relative));
}

Vec3 tilted() { return glm::normalize(Vec3(1, 2, -2)); }

}  // namespace

TEST_CASE("point light: Φ = 4π I, as its emission integrates", "[lights][flux]") {
    PointLight p;
    p.position = {1, -2, 0.5};
    p.intensity = {1, 2, 0.25};
    const Color flux = emittedFlux(p);
    CHECK(flux.g == Approx(8 * kPi));
    checkClose(flux, integrateEmission(p, p.position, 400, 400), 1e-9);
}

TEST_CASE("spot light: Φ = 2π I (1 − cos^(n+1) Θ) / (n + 1), as its emission integrates", "[lights][flux]") {
    struct Case {
        double cutoffDeg, exponent;
    };
    for (const Case c :
         {Case{30, 20}, Case{60, 1}, Case{45, 0}, Case{120, 2}, Case{150, 0}, Case{180, 0}, Case{90, 7.5}}) {
        CAPTURE(c.cutoffDeg, c.exponent);
        SpotLight s;
        s.position = {0.5, 0, 2};
        s.axis = tilted();
        s.cutoffDeg = c.cutoffDeg;
        s.exponent = c.exponent;
        s.intensity = {1, 0.5, 3};
        const Color flux = emittedFlux(s);
        // The formula itself at the cases one can do by hand: a 180° cone with n = 0 is a point light,
        // a 90° cone with n = 0 a hemisphere (2π I), and n > 0 beyond 90° is cut by max(0, cos α).
        if (c.cutoffDeg == 180 && c.exponent == 0) CHECK(flux.r == Approx(4 * kPi));
        if (c.cutoffDeg == 120) CHECK(flux.r == Approx(2 * kPi / 3));
        // The cone's edge crosses the grid's cells: the midpoint rule is accurate to O(1/N²) away from
        // it and O(1/N) of the cells along it, a few 1e-5 here.
        checkClose(flux, integrateEmission(s, s.position, 1000, 1000), 2e-4);
    }
}

TEST_CASE("goniometric light: Φ = intensity · ∫ table dω, as its emission integrates", "[lights][flux]") {
    GoniometricLight g;
    g.position = {0, 1, 0};
    g.axis = tilted();
    g.phiZero = glm::normalize(anyPerpendicular(g.axis));
    g.intensity = {2, 1, 0.5};
    g.table.thetaDeg = {0, 30, 60, 90, 120, 180};
    g.table.phiDeg = {0, 90, 180, 270, 360};
    for (std::size_t p = 0; p < g.table.phiDeg.size(); ++p)
        for (double t : {100.0, 90.0, 60.0, 20.0, 5.0, 0.0})
            g.table.values.push_back(t * (p == 1 ? 1.5 : 1.0) + (p == 2 ? 10 : 0));
    for (TableInterpolation interpolation :
         {TableInterpolation::Nearest, TableInterpolation::Bilinear, TableInterpolation::CatmullRom}) {
        CAPTURE(toString(interpolation));
        g.table.interpolation = interpolation;
        // The table's kinks (bilinear) and steps (nearest) cross the grid: about 4e-5 at 800².
        checkClose(emittedFlux(g), integrateEmission(g, g.position, 800, 800), 2e-4);
    }
}

TEST_CASE("area light: Φ = π L A one-sided, 2π L A two-sided, as its irradiance integrates", "[lights][flux]") {
    AreaLight rectangle;
    rectangle.center = {0.2, 0.1, 1};
    rectangle.edgeU = {0.8, 0, 0.3};
    rectangle.edgeV = {0, 0.5, 0};
    rectangle.radiance = {3, 2, 1};
    AreaLight disk = rectangle;
    disk.shape = AreaShape::Disk;
    disk.diskNormal = tilted();
    disk.radius = 0.4;
    AreaLight polygon = rectangle;
    polygon.shape = AreaShape::Polygon;
    polygon.polygonOffsets = {{-0.3, -0.2, 0}, {0.4, -0.3, 0}, {0.5, 0.3, 0}, {-0.2, 0.4, 0}, {-0.45, 0.1, 0}};
    for (AreaLight light : {rectangle, disk, polygon}) {
        for (bool twoSided : {false, true}) {
            CAPTURE(toString(light.shape), twoSided);
            light.twoSided = twoSided;
            const Color flux = emittedFlux(light);
            CHECK(flux.r == Approx((twoSided ? 2 : 1) * kPi * 3 * light.area()));
            checkClose(flux, integrateIrradiance(light, 2.5, 400, 400), 2e-5);
        }
    }
}

TEST_CASE("directional light: no finite flux", "[lights][flux]") {
    Light sun{"sun", DirectionalLight{{0, 0, 1}, {1, 1, 1}}, true, {}};
    CHECK_FALSE(emittedFlux(sun).has_value());
    Light bulb{"bulb", PointLight{{0, 0, 1}, {1, 1, 1}, {}}, true, {}};
    REQUIRE(emittedFlux(bulb).has_value());
    CHECK(emittedFlux(bulb)->r == Approx(4 * kPi));
}
