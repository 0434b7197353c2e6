// The lab's photometry helpers without a display (photometry_view.hpp): the C-plane to light-frame φ
// mapping the polar diagram uses, and the editor's shape switch and scaling of area lights.
#include <catch2/catch.hpp>

#include <cmath>

#include "app/ui/photometry_view.hpp"
#include "lightlab/photometry/area_irradiance.hpp"

using namespace lightlab;

TEST_CASE("the polar diagram's C-plane C is the light frame's phi = 360 - C", "[lab][photometry]") {
    CHECK(lab::lightFramePhiOfCPlane(0) == Approx(0));
    CHECK(lab::lightFramePhiOfCPlane(90) == Approx(270));
    CHECK(lab::lightFramePhiOfCPlane(180) == Approx(180));
    CHECK(lab::lightFramePhiOfCPlane(270) == Approx(90));
    CHECK(lab::lightFramePhiOfCPlane(245) == Approx(115));
    CHECK(lab::lightFramePhiOfCPlane(360) == Approx(0).margin(1e-12));
}

TEST_CASE("switching an area light's shape keeps its centre, front side and area", "[lab][photometry]") {
    AreaLight rect;
    rect.center = {0.3, 2.0, -0.4};
    rect.edgeU = {0.8, 0, 0};
    rect.edgeV = {0, 0, 0.6};  // front: u × v = (0, -0.48, 0), facing down
    const AreaShape shapes[] = {AreaShape::Rectangle, AreaShape::Disk, AreaShape::Polygon};
    for (AreaShape from : shapes)
        for (AreaShape to : shapes) {
            INFO(toString(from) << " -> " << toString(to));
            AreaLight a = rect;
            lab::setAreaShape(a, from);
            const double area = a.area();
            const Vec3 n = a.normal();
            CHECK(area == Approx(0.48).epsilon(1e-12));
            CHECK(n.y == Approx(-1).epsilon(1e-12));
            CHECK(lab::setAreaShape(a, to) == (from != to));
            CHECK(a.shape == to);
            CHECK(a.area() == Approx(area).epsilon(1e-12));
            CHECK(glm::dot(a.normal(), n) == Approx(1).epsilon(1e-12));
            CHECK(glm::length(a.center - rect.center) == Approx(0).margin(1e-15));
            // Seen from far below, every shape of the same area and front is the same light:
            // Ω⊥ → A cos θ cos θ' / d² (core's closed form, to the shapes' size² / d² ≈ 1e-5).
            const Vec3 x = rect.center + Vec3(0, -100, 0);
            CHECK(projectedSolidAngle(a, x, Vec3(0, 1, 0)) == Approx(area / 1e4).epsilon(1e-4));
            // And a scaled copy has the area times the factor squared.
            AreaLight big = a;
            lab::scaleAreaLight(big, 2);
            CHECK(big.area() == Approx(4 * area).epsilon(1e-12));
        }
}
