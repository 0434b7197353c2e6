// The explained path against an independent implementation of the local model (E16), superposition,
// float against double, skip reasons and the display step.
#include <catch2/catch.hpp>

#include <random>

#include "independent_model.hpp"
#include "lightlab/display.hpp"
#include "lightlab/shade_explained.hpp"
#include "test_helpers.hpp"

using namespace lightlab;
using namespace testing_helpers;

namespace {

independent::V iv(const Vec3& v) { return {v.x, v.y, v.z}; }
independent::V iv(const Color& c) { return {c.r, c.g, c.b}; }

/// A random scene of directional, point and spot lights, and a random surface point with a normal
/// facing the camera's side (so that most terms are non-zero), plus its independent twin.
struct RandomCase {
    Scene scene;
    SurfacePointT<double> point;
    independent::Input twin;
};

RandomCase randomCase(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 1), angle(5, 175);
    auto randomUnit = [&] {
        for (;;) {
            Vec3 v(u(rng), u(rng), u(rng));
            if (length(v) > 0.1 && length(v) < 1) return glm::normalize(v);
        }
    };
    auto randomColor = [&] { return Color{pos(rng), pos(rng), pos(rng)}; };
    RandomCase c;
    Scene& s = c.scene;
    s.model = std::array{LightingModel::Lambert, LightingModel::Phong, LightingModel::BlinnPhong}[rng() % 3];
    s.display = rng() % 2 ? DisplayMode::Clamp : DisplayMode::PreserveHue;
    s.camera.position = randomUnit() * 6.0 + Vec3(0, 0, 2);
    s.camera.target = {0, 0, 0};
    s.camera.viewer = rng() % 2 ? ViewerMode::Local : ViewerMode::Infinite;
    s.ambient = randomColor() * 0.3;
    const int lights = 1 + int(rng() % 6);
    for (int j = 0; j < lights; ++j) {
        const Attenuation att{pos(rng), pos(rng) * 0.5, pos(rng) * 0.3};
        switch (rng() % 3) {
            case 0: s.lights.push_back(directionalLight("d", randomUnit(), randomColor())); break;
            case 1: s.lights.push_back(pointLight("p", randomUnit() * 4.0, randomColor(), att)); break;
            default: {
                const Vec3 p = randomUnit() * 4.0;
                s.lights.push_back(spotLight("s", p, -p + randomUnit(), angle(rng), pos(rng) * 30, randomColor(), att));
            }
        }
    }
    c.point.x = randomUnit() * 0.5;
    c.point.n = randomUnit();
    c.point.material = material(randomColor(), randomColor(), 1 + pos(rng) * 100);

    independent::Input& t = c.twin;
    t.x = iv(c.point.x);
    t.n = iv(glm::normalize(c.point.n));
    t.infinite = s.camera.viewer == ViewerMode::Infinite;
    t.eye = t.infinite ? iv(s.camera.position - s.camera.target) : iv(s.camera.position);
    t.rd = iv(c.point.material.diffuse);
    t.rs = iv(c.point.material.specular);
    t.shininess = c.point.material.shininess;
    t.ambient = iv(s.ambient);
    t.model = s.model == LightingModel::Lambert ? independent::Lambert
              : s.model == LightingModel::Phong ? independent::Phong
                                                : independent::BlinnPhong;
    t.preserveHue = s.display == DisplayMode::PreserveHue;
    for (const Light& light : s.lights) {
        independent::Light L;
        if (auto* d = std::get_if<DirectionalLight>(&light.source)) {
            L.kind = independent::Directional;
            L.direction = iv(d->direction);
            L.intensity = iv(d->intensity);
        } else if (auto* p = std::get_if<PointLight>(&light.source)) {
            L.kind = independent::Point;
            L.position = iv(p->position);
            L.intensity = iv(p->intensity);
            L.kc = p->attenuation.constant;
            L.kl = p->attenuation.linear;
            L.kq = p->attenuation.quadratic;
        } else if (auto* sp = std::get_if<SpotLight>(&light.source)) {
            L.kind = independent::Spot;
            L.position = iv(sp->position);
            L.direction = iv(sp->axis);
            L.intensity = iv(sp->intensity);
            L.kc = sp->attenuation.constant;
            L.kl = sp->attenuation.linear;
            L.kq = sp->attenuation.quadratic;
            L.cutoffDeg = sp->cutoffDeg;
            L.exponent = sp->exponent;
        }
        t.lights.push_back(L);
    }
    return c;
}

void requireClose(const Color& got, const independent::V& want, double relative, const char* what) {
    INFO(what << ": got (" << got.r << ", " << got.g << ", " << got.b << "), want (" << want.x << ", " << want.y << ", "
              << want.z << ")");
    REQUIRE(got.r == Approx(want.x).epsilon(relative).margin(1e-12));
    REQUIRE(got.g == Approx(want.y).epsilon(relative).margin(1e-12));
    REQUIRE(got.b == Approx(want.z).epsilon(relative).margin(1e-12));
}

}  // namespace

TEST_CASE("the explained double path agrees with an independent implementation on random scenes",
          "[shade][independent]") {
    std::mt19937 rng(20261214);
    int nonTrivial = 0;
    for (int i = 0; i < 3000; ++i) {
        RandomCase c = randomCase(rng);
        const ShadeResult got = shadeExplained(c.scene, c.point);
        const independent::Output want = independent::shade(c.twin);
        INFO("case " << i);
        requireClose(got.total, want.total, 1e-9, "total");
        requireClose(got.displayed, want.display, 1e-9, "display");
        for (std::size_t j = 0; j < got.lights.size(); ++j) {
            requireClose(got.lights[j].diffuse, want.diffuse[j], 1e-9, "diffuse");
            requireClose(got.lights[j].specular, want.specular[j], 1e-9, "specular");
            if (maxChannel(got.lights[j].specular) > 1e-3) ++nonTrivial;
        }
    }
    CHECK(nonTrivial > 200);  // the comparison exercised real highlights, not only zeros
}

TEST_CASE("superposition: the sum of single-light scenes equals the scene", "[shade][superposition]") {
    std::mt19937 rng(99);
    for (int i = 0; i < 300; ++i) {
        RandomCase c = randomCase(rng);
        const ShadeResult all = shadeExplained(c.scene, c.point);
        Color sum = all.ambient;
        for (std::size_t j = 0; j < c.scene.lights.size(); ++j) {
            Scene one = c.scene;
            one.lights = {c.scene.lights[j]};
            const ShadeResult single = shadeExplained(one, c.point);
            sum += single.total - single.ambient;
        }
        for (int ch = 0; ch < 3; ++ch) REQUIRE(all.total[ch] == Approx(sum[ch]).epsilon(1e-12));
    }
}

TEST_CASE("the float explained path stays within 1e-4 relative (or 1e-5 absolute) of double", "[shade][float]") {
    // Measured bound for these inputs (exponents ≤ 100, no cone edges within 1e-4): see docs/numerics.md.
    std::mt19937 rng(4242);
    for (int i = 0; i < 2000; ++i) {
        RandomCase c = randomCase(rng);
        const ShadeResult d = shadeExplained(c.scene, c.point);
        SurfacePointT<float> pf{Vec3F(c.point.x), Vec3F(c.point.n), c.point.material};
        const ShadeResultF f = shadeExplained(c.scene, pf);
        // Points within 1e-4 of a spot's cone edge may flip sides in float: skip those cases.
        bool nearEdge = false;
        for (std::size_t j = 0; j < c.scene.lights.size(); ++j)
            if (auto* s = std::get_if<SpotLight>(&c.scene.lights[j].source))
                nearEdge |= std::abs(d.lights[j].cosAlpha - std::cos(s->cutoffDeg * M_PI / 180)) < 1e-4;
        if (nearEdge) continue;
        for (int ch = 0; ch < 3; ++ch) REQUIRE(double(f.total[ch]) == Approx(d.total[ch]).epsilon(1e-4).margin(1e-5));
    }
}

TEST_CASE("the Phong table at the centre of the ball: diffuse r_d I cos φ, specular r_s I cos^p φ",
          "[shade][phong-table]") {
    // Seed: the table's rows φ = 60°, 25°, 0°. At the ball's centre n = e (infinite viewer).
    for (double phi : {60.0, 25.0, 0.0}) {
        Scene s;
        s.model = LightingModel::Phong;
        s.camera.viewer = ViewerMode::Infinite;
        s.camera.position = {0, 0, 8};
        s.ambient = {0.2, 0.2, 0.2};
        const double r = phi * M_PI / 180;
        s.lights = {directionalLight("sun", {std::sin(r), 0, std::cos(r)}, {0.8, 0.8, 0.8})};
        SurfacePointT<double> p{{0, 0, 1}, {0, 0, 1}, material({0.2, 0.4, 0.9}, {0.8, 0.8, 0.8}, 20)};
        const ShadeResult res = shadeExplained(s, p);
        CHECK(res.ambient.b == Approx(0.9 * 0.2));
        CHECK(res.lights[0].diffuse.b == Approx(0.9 * 0.8 * std::cos(r)));
        CHECK(res.lights[0].specular.g == Approx(0.8 * 0.8 * std::pow(std::cos(r), 20)));
        CHECK(res.total.b == Approx(0.18 + 0.72 * std::cos(r) + 0.64 * std::pow(std::cos(r), 20)));
    }
}

TEST_CASE("skipped terms say why", "[shade][skip]") {
    Scene s;
    s.model = LightingModel::BlinnPhong;
    s.camera.position = {0, 0, 5};
    s.lights = {directionalLight("behind", {0, 0, -1}, {1, 1, 1}),
                spotLight("narrow", {0, 0, 3}, {1, 0, -0.2}, 10, 2, {1, 1, 1}),
                directionalLight("front", {0, 0, 1}, {1, 1, 1})};
    SurfacePointT<double> p{{0, 0, 0}, {0, 0, 1}, material({0.5, 0.5, 0.5}, {0, 0, 0}, 10)};
    const ShadeResult res = shadeExplained(s, p);
    CHECK(res.lights[0].skipped() == SkipReason::LightBehindSurface);
    CHECK(isBlack(res.lights[0].diffuse));
    CHECK(res.lights[1].skipped() == SkipReason::OutsideSpotCone);
    CHECK(res.lights[2].skippedDiffuse == SkipReason::None);
    CHECK(res.lights[2].skippedSpecular == SkipReason::ZeroSpecularColor);
    s.model = LightingModel::Lambert;
    p.material.specular = {1, 1, 1};
    CHECK(shadeExplained(s, p).lights[2].skippedSpecular == SkipReason::LambertModel);
}

TEST_CASE("an infinite viewer has one e for every point; a local viewer's e points at the camera", "[shade][viewer]") {
    Camera cam;
    cam.position = {1, 2, 8};
    cam.target = {0, 0, 0};
    cam.viewer = ViewerMode::Infinite;
    const Vec3 e1 = eyeDirection<double>(cam, Vec3(0, 0, 0)), e2 = eyeDirection<double>(cam, Vec3(3, -2, 1));
    CHECK(e1 == e2);
    CHECK(dot(e1, glm::normalize(cam.position)) == Approx(1.0));
    cam.viewer = ViewerMode::Local;
    const Vec3 x(3, -2, 1);
    CHECK(dot(eyeDirection<double>(cam, x), glm::normalize(cam.position - x)) == Approx(1.0));
}

TEST_CASE("the display step: clamp per channel, or keep hue and saturation", "[display]") {
    const Color over{2.0, 1.0, 0.5};
    const Color clamped = applyDisplay(DisplayMode::Clamp, over);
    CHECK(clamped == Color{1.0, 1.0, 0.5});  // hue shifts toward yellow
    const Color kept = applyDisplay(DisplayMode::PreserveHue, over);
    CHECK(kept.r == Approx(1.0));
    CHECK(kept.g == Approx(0.5));
    CHECK(kept.b == Approx(0.25));  // the ratios 4 : 2 : 1 survive
    CHECK(applyDisplay(DisplayMode::PreserveHue, Color{0.5, 0.2, 0.1}) == Color{0.5, 0.2, 0.1});  // ≤ 1: unchanged
    CHECK(applyDisplay(DisplayMode::PreserveHue, Color{-1.0, 3.0, 1.5}) == Color{0.0, 1.0, 0.5});
    CHECK(toLevel8(0.5) == 128);
    CHECK(toLevel8(1.0) == 255);
    CHECK(toLevel8(-0.1) == 0);
}
