// Geometry and rendering: the camera's pixel convention, the hit buffer, term images.
#include <catch2/catch.hpp>

#include <random>

#include "lightlab/display.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"

using namespace lightlab;

TEST_CASE("S1's unit sphere covers 823,592 of its 1024x1024 pixels", "[render][camera]") {
    // The figure is the benchmark README's (bench/README.md), not ours.
    const Scene s1 = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(s1, s1.width, s1.height);
    CHECK(hits.coveredPixels() == 823592);
}

TEST_CASE("a world point projects back onto the pixel whose ray hit it", "[render][camera]") {
    Camera cam;
    cam.position = {1, 2, 7};
    cam.target = {0, 0, 0};
    cam.fovDeg = 40;
    for (Projection proj : {Projection::Perspective, Projection::Orthographic}) {
        cam.projection = proj;
        for (double px : {0.5, 100.25, 639.5}) {
            for (double py : {0.5, 200.0, 479.5}) {
                const Ray ray = cam.rayThroughPixel(px, py, 640, 480);
                const Point3 p = ray.origin + 3.0 * ray.direction;
                double qx = 0, qy = 0;
                REQUIRE(cam.projectToPixel(p, 640, 480, qx, qy));
                CHECK(qx == Approx(px).margin(1e-9));
                CHECK(qy == Approx(py).margin(1e-9));
            }
        }
    }
}

TEST_CASE("ray hits on sphere, plane and box have unit normals facing the ray", "[render][geometry]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const Shape shapes[] = {Sphere{{0, 0, 0}, 1}, Plane{{0, -0.5, 0}, {0, 1, 0}, 0}, Box{{0, 0, 0}, {1, 2, 0.5}}};
    for (const Shape& shape : shapes) {
        int hits = 0;
        for (int i = 0; i < 500; ++i) {
            const Ray ray{Vec3(u(rng), u(rng), 5), glm::normalize(Vec3(u(rng) * 0.2, u(rng) * 0.2, -1))};
            if (auto hit = intersect(shape, ray)) {
                ++hits;
                CHECK(length(hit->normal) == Approx(1.0));
                CHECK(dot(hit->normal, ray.direction) < 0);
                CHECK(length(hit->position - (ray.origin + hit->t * ray.direction)) < 1e-9);
            }
        }
        CHECK(hits > 50);
    }
}

TEST_CASE("ambient + diffuse + specular images add up to the total image", "[render][terms]") {
    const Scene s1 = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(s1, 96, 96);
    const auto total = renderImage(s1, hits, Term::Total).linear;
    const auto a = renderImage(s1, hits, Term::Ambient).linear, d = renderImage(s1, hits, Term::Diffuse).linear,
               sp = renderImage(s1, hits, Term::Specular).linear;
    int covered = 0;
    for (std::size_t i = 0; i < total.size(); ++i) {
        if (!hits.pixels[i].hit()) continue;
        ++covered;
        for (int c = 0; c < 3; ++c) REQUIRE(total[i][c] == Approx(a[i][c] + d[i][c] + sp[i][c]).epsilon(1e-12));
    }
    CHECK(covered > 1000);
}

TEST_CASE("renderImage's pixels are the explained path's display values at each hit", "[render]") {
    const Scene s1 = loadScene(LIGHTLAB_SOURCE_DIR "/bench/S1.json");
    const HitBuffer hits = traceHitBuffer(s1, 64, 64);
    const RenderedImage image = renderImage(s1, hits);
    for (int y = 0; y < 64; y += 7) {
        for (int x = 0; x < 64; x += 5) {
            const std::size_t i = std::size_t(y * 64 + x);
            const PixelHit& h = hits.at(x, y);
            if (!h.hit()) {
                CHECK(image.rgba8[4 * i] == 0);
                continue;
            }
            const ShadeResult r =
                shadeExplained(s1, SurfacePointT<double>{h.position, h.normal, s1.objects[0].material});
            CHECK(int(image.rgba8[4 * i + 1]) == int(toLevel8(r.displayed.g)));
        }
    }
}

TEST_CASE("an implementation that is not built is a clear error, not a black image", "[render]") {
    Scene s;
    const HitBuffer hits = traceHitBuffer(s, 4, 4);
    if (!hasPixelShader(ShadingImpl::Student))
        CHECK_THROWS_WITH(renderImage(s, hits, Term::Total, ShadingImpl::Student),
                          Catch::Matchers::Contains("student"));
}
