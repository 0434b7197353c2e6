// The closed forms of an area light's projected solid angle ∫ max(0, n·ω) dω, against published
// form factors (Howell's catalog) and against quadrature of the defining integral
// ∫ max(0, n·l) |cos θ'| / d² dA written out in this file (independent of core's code).
#include <cmath>
#include <functional>
#include <numbers>

#include "lightlab/photometry/area_irradiance.hpp"
#include "photometry_test_helpers.hpp"

using namespace lightlab;
constexpr double kPi = std::numbers::pi;

namespace {

/// Howell's catalog, a differential element on the normal through a corner of a parallel
/// rectangle a × b at distance c: F = 1/(2π) [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))].
double cornerFormFactor(double a, double b, double c) {
    const double A = a / c, B = b / c;
    return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
            B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
           (2 * kPi);
}

/// The integrand of the projected solid angle at a point y of the light with unit normal m.
double integrand(const Vec3& x, const Vec3& n, const Vec3& y, const Vec3& m) {
    const Vec3 d = y - x;
    const double r2 = glm::dot(d, d), r = std::sqrt(r2);
    return std::max(0.0, glm::dot(n, d) / r) * std::abs(glm::dot(m, d)) / r / r2;
}

/// Midpoint rule on the parallelogram center ± u/2 ± v/2 (k × k cells).
double quadratureParallelogram(const Vec3& x, const Vec3& n, const Vec3& center, const Vec3& u, const Vec3& v, int k) {
    const Vec3 m = glm::normalize(glm::cross(u, v));
    double sum = 0;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
            sum += integrand(x, n, center + ((i + 0.5) / k - 0.5) * u + ((j + 0.5) / k - 0.5) * v, m);
    return sum * glm::length(glm::cross(u, v)) / (double(k) * k);
}

/// Midpoint rule on a disk in polar coordinates with equal-area rings.
double quadratureDisk(const Vec3& x, const Vec3& n, const Vec3& center, const Vec3& m, double R, int rings,
                      int sectors) {
    const Vec3 u = anyPerpendicular(m), v = glm::cross(m, u);
    double sum = 0;
    for (int i = 0; i < rings; ++i) {
        const double r = R * std::sqrt((i + 0.5) / rings);
        for (int j = 0; j < sectors; ++j) {
            const double t = 2 * kPi * (j + 0.5) / sectors;
            sum += integrand(x, n, center + r * (std::cos(t) * u + std::sin(t) * v), m);
        }
    }
    return sum * kPi * R * R / (double(rings) * sectors);
}

/// Midpoint rule on a triangle (k² sub-triangles by barycentric subdivision of a k × k grid).
double quadratureTriangle(const Vec3& x, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, int k) {
    const Vec3 m = glm::normalize(glm::cross(b - a, c - a));
    double sum = 0;
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k - i; ++j) {
            // The upward sub-triangle (i, j) and, except on the diagonal, the downward one.
            sum += integrand(x, n, a + ((i + 1.0 / 3) / k) * (b - a) + ((j + 1.0 / 3) / k) * (c - a), m);
            if (j < k - i - 1)
                sum += integrand(x, n, a + ((i + 2.0 / 3) / k) * (b - a) + ((j + 2.0 / 3) / k) * (c - a), m);
        }
    return sum * 0.5 * glm::length(glm::cross(b - a, c - a)) / (double(k) * k);
}

AreaLight rectangle(const Vec3& center, const Vec3& u, const Vec3& v) {
    AreaLight a;
    a.shape = AreaShape::Rectangle;
    a.center = center;
    a.edgeU = u;
    a.edgeV = v;
    return a;
}

AreaLight disk(const Vec3& center, const Vec3& normal, double radius) {
    AreaLight a;
    a.shape = AreaShape::Disk;
    a.center = center;
    a.diskNormal = glm::normalize(normal);
    a.radius = radius;
    return a;
}

AreaLight polygon(const std::vector<Vec3>& vertices) {
    AreaLight a;
    a.shape = AreaShape::Polygon;
    Vec3 mean(0);
    for (const Vec3& v : vertices) mean += v;
    a.center = mean / double(vertices.size());
    for (const Vec3& v : vertices) a.polygonOffsets.push_back(v - a.center);
    return a;
}

}  // namespace

TEST_CASE("rectangle: Lambert's formula equals Howell's corner form factor times pi", "[area][closed-form]") {
    // A rectangle a × b in the plane z = c facing down; the point at the origin below its corner.
    for (auto [a, b, c] : {std::tuple{1.0, 1.0, 1.0}, {2.0, 0.5, 0.3}, {0.1, 3.0, 2.0}, {10.0, 10.0, 0.01}}) {
        INFO(a << " x " << b << " at " << c);
        const AreaLight light = rectangle({a / 2, b / 2, c}, {0, b, 0}, {a, 0, 0});  // u × v = −z: the front faces down
        REQUIRE(light.normal().z == Approx(-1));
        CHECK(projectedSolidAngle(light, {0, 0, 0}, {0, 0, 1}) ==
              Approx(kPi * cornerFormFactor(a, b, c)).epsilon(1e-12));
        // Below its centre: four corner rectangles of a/2 × b/2.
        CHECK(projectedSolidAngle(light, {a / 2, b / 2, 0}, {0, 0, 1}) ==
              Approx(4 * kPi * cornerFormFactor(a / 2, b / 2, c)).epsilon(1e-12));
    }
}

TEST_CASE("rectangle: a tilted light and receiver equal the quadrature of the defining integral",
          "[area][closed-form]") {
    const AreaLight light = rectangle({0.2, 0.1, 1.5}, {1.2, 0, 0.3}, {0, -0.8, 0.2});
    const Vec3 x(-0.3, 0.4, 0.1);
    const Vec3 n = glm::normalize(Vec3(0.2, -0.1, 1));
    const double reference = quadratureParallelogram(x, n, light.center, light.edgeU, light.edgeV, 1500);
    CHECK(projectedSolidAngle(light, x, n) == Approx(reference).epsilon(1e-5));
}

TEST_CASE("polygons clipped at the horizon equal the quadrature with max(0, n·l)", "[area][closed-form][horizon]") {
    // The receiver's tangent plane cuts through the light: only the part above it counts.
    const Vec3 x(0, 0, 0);
    const Vec3 n = glm::normalize(Vec3(1, 0, 0.4));
    const AreaLight rect = rectangle({-0.2, 0, 1}, {2, 0, 0}, {0, -1.5, 0});
    const double rectReference = quadratureParallelogram(x, n, rect.center, rect.edgeU, rect.edgeV, 2000);
    CHECK(projectedSolidAngle(rect, x, n) == Approx(rectReference).epsilon(2e-5));
    CHECK(rectReference > 0);

    const Vec3 a(-1, -1, 1), b(1.5, -0.5, 1.2), c(0.2, 1.2, 0.8);
    AreaLight tri = polygon({a, c, b});  // ordered so that its front faces the origin
    tri.twoSided = false;
    REQUIRE(glm::dot(tri.normal(), x - tri.center) > 0);
    CHECK(projectedSolidAngle(tri, x, n) == Approx(quadratureTriangle(x, n, a, b, c, 2000)).epsilon(2e-5));
}

TEST_CASE("disk: the arc integral equals Howell's parallel and perpendicular form factors",
          "[area][closed-form][disk]") {
    // Disk of radius R in z = 0 facing up; the point at height h and offset a from the axis.
    const double R = 0.7, h = 1.3;
    for (double a : {0.0, 0.3, 0.9, 2.5}) {
        INFO("offset " << a);
        const AreaLight light = disk({0, 0, 0}, {0, 0, 1}, R);
        const double s = h * h + a * a + R * R;
        // Parallel element facing the disk: F = ½ [1 − (h² + a² − R²) / √((h² + a² + R²)² − 4 a² R²)].
        const double parallel = 0.5 * (1 - (h * h + a * a - R * R) / std::sqrt(s * s - 4 * a * a * R * R));
        CHECK(projectedSolidAngle(light, {a, 0, h}, {0, 0, -1}) == Approx(kPi * parallel).epsilon(1e-12));
        // Element perpendicular to the disk, facing the axis, its plane clear of the disk (a > R):
        // F = h/(2a) [(h² + a² + R²) / √((h² + a² + R²)² − 4 a² R²) − 1].
        if (a > R) {
            const double perpendicular = h / (2 * a) * (s / std::sqrt(s * s - 4 * a * a * R * R) - 1);
            CHECK(projectedSolidAngle(light, {a, 0, h}, {-1, 0, 0}) == Approx(kPi * perpendicular).epsilon(1e-12));
        }
    }
    // On the axis: π R² / (R² + h²).
    CHECK(projectedSolidAngle(disk({0, 0, 2}, {0, 0, -1}, 0.5), {0, 0, 0}, {0, 0, 1}) ==
          Approx(kPi * 0.25 / 4.25).epsilon(1e-12));
}

TEST_CASE("disk: tilted, and cut by the horizon, equals the quadrature of the defining integral",
          "[area][closed-form][disk][horizon]") {
    const AreaLight tilted = disk({0.4, -0.2, 1.1}, {0.3, 0.2, -1}, 0.6);
    const Vec3 x(0.1, 0.2, 0), n = glm::normalize(Vec3(0.1, 0.3, 1));
    CHECK(projectedSolidAngle(tilted, x, n) ==
          Approx(quadratureDisk(x, n, tilted.center, tilted.normal(), 0.6, 1000, 3000)).epsilon(1e-5));
    // The receiver's plane cuts the disk (the point sits beside and just below it, tilted toward it).
    AreaLight cut = disk({0, 0, 0}, {0, 0, 1}, 0.7);
    cut.twoSided = true;
    for (const auto& [p, normal] : {std::pair{Vec3(0.3, 0.2, 0.4), Vec3(1, 0.3, 0.2)},
                                    {Vec3(1.5, 0, 0.2), Vec3(-1, 0, -0.4)},
                                    {Vec3(0, 0, -0.5), Vec3(0.8, 0, 1)}}) {
        const Vec3 m = glm::normalize(normal);
        INFO(p.x << " " << p.y << " " << p.z);
        const double reference = quadratureDisk(p, m, cut.center, cut.normal(), 0.7, 1500, 4000);
        CHECK(reference > 0);
        CHECK(projectedSolidAngle(cut, p, m) == Approx(reference).epsilon(5e-5));
    }
}

TEST_CASE("a square polygon equals the rectangle; a 512-gon approaches the disk", "[area][closed-form][polygon]") {
    const Vec3 x(0.3, -0.2, 0), n = glm::normalize(Vec3(0.1, 0.2, 1));
    const AreaLight rect = rectangle({0, 0, 1}, {0, 1, 0}, {1, 0, 0});
    const AreaLight square = polygon(rect.corners());
    CHECK(square.normal().z == Approx(rect.normal().z));
    CHECK(projectedSolidAngle(square, x, n) == Approx(projectedSolidAngle(rect, x, n)).epsilon(1e-12));

    std::vector<Vec3> ring;
    const int sides = 512;
    for (int k = 0; k < sides; ++k) {  // clockwise seen from +z: the front faces down
        const double t = -2 * kPi * k / sides;
        ring.push_back({0.5 * std::cos(t), 0.5 * std::sin(t), 1});
    }
    const double polygonValue = projectedSolidAngle(polygon(ring), x, n);
    const double diskValue = projectedSolidAngle(disk({0, 0, 1}, {0, 0, -1}, 0.5), x, n);
    // The inscribed 512-gon has (sin(2π/512)/(2π/512)) of the disk's area: 2.5e-5 less.
    CHECK(polygonValue < diskValue);
    CHECK(polygonValue == Approx(diskValue).epsilon(5e-5));
}

TEST_CASE("one-sided lights are dark behind; two-sided ones light both sides alike", "[area][closed-form][sides]") {
    AreaLight light = rectangle({0, 0, 1}, {0, 1, 0}, {1, 0, 0});  // front faces −z
    const Vec3 below(0.1, 0.2, 0), above(0.1, 0.2, 2);
    CHECK(projectedSolidAngle(light, below, {0, 0, 1}) > 0);
    CHECK(projectedSolidAngle(light, above, {0, 0, -1}) == 0.0);  // behind its front
    light.twoSided = true;
    CHECK(projectedSolidAngle(light, above, {0, 0, -1}) ==
          Approx(projectedSolidAngle(light, below, {0, 0, 1})).epsilon(1e-12));
    // Reversing a polygon's vertices turns its front around.
    std::vector<Vec3> corners = light.corners();
    AreaLight front = polygon(corners);
    std::reverse(corners.begin(), corners.end());
    AreaLight back = polygon(corners);
    CHECK(projectedSolidAngle(front, below, {0, 0, 1}) > 0);
    CHECK(projectedSolidAngle(back, below, {0, 0, 1}) == 0.0);
    CHECK(projectedSolidAngle(back, above, {0, 0, -1}) > 0);
}

TEST_CASE("a light wholly below the horizon, or seen edge-on, adds nothing", "[area][closed-form]") {
    const AreaLight light = rectangle({0, 0, 1}, {0, 1, 0}, {1, 0, 0});
    CHECK(projectedSolidAngle(light, {0, 0, 0}, {0, 0, -1}) == 0.0);  // the receiver faces away
    CHECK(projectedSolidAngle(light, {3, 0, 1}, {-1, 0, 0}) == 0.0);  // in the light's plane
    const AreaLight d = disk({0, 0, 1}, {0, 0, -1}, 0.5);
    CHECK(projectedSolidAngle(d, {0, 0, 0}, {0, 0, -1}) == 0.0);
    CHECK(projectedSolidAngle(d, {2, 0, 1}, {-1, 0, 0}) == 0.0);
}
