// The tests must be able to fail: each deliberately wrong formula below must be caught by the same
// comparison that test_shade_explained.cpp uses to accept core.
#include <catch2/catch.hpp>

#include <random>

#include "independent_model.hpp"
#include "lightlab/shade_explained.hpp"
#include "test_helpers.hpp"

using namespace lightlab;
using namespace testing_helpers;

namespace {

bool close(const Color& a, const independent::V& b) {
    auto near = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)) + 1e-12; };
    return near(a.r, b.x) && near(a.g, b.y) && near(a.b, b.z);
}

/// How many of `cases` random points a mutated model gets visibly wrong (the total before display).
int disagreements(independent::Mutation m, int cases) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1), pos(0.1, 1);
    auto unitVec = [&] { return glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0, 0, 1e-3)); };
    int wrong = 0;
    for (int i = 0; i < cases; ++i) {
        Scene s;
        s.model = i % 2 ? LightingModel::Phong : LightingModel::BlinnPhong;
        s.camera.position = Vec3(0, 0, 6) + unitVec();
        s.ambient = {0.1, 0.2, 0.3};
        s.lights = {directionalLight("d", unitVec(), {pos(rng), pos(rng), pos(rng)}),
                    pointLight("p", unitVec() * 3.0, {pos(rng), pos(rng), pos(rng)}, {1, 0.3, 0.2}),
                    spotLight("s", Vec3(0, 0, 3), Vec3(0, 0, -1) + unitVec() * 0.1, 4, 5, {2, 2, 2}, {1, 0, 0.1})};
        SurfacePointT<double> p{unitVec() * 0.3, unitVec() + Vec3(0, 0, 0.5),
                                material({0.9, 0.5, 0.2}, {0.3, 0.6, 0.9}, 1 + 40 * pos(rng))};
        p.n = glm::normalize(p.n);
        independent::Input in;
        in.x = {p.x.x, p.x.y, p.x.z};
        in.n = {p.n.x, p.n.y, p.n.z};
        in.eye = {s.camera.position.x, s.camera.position.y, s.camera.position.z};
        in.infinite = false;
        in.rd = {0.9, 0.5, 0.2};
        in.rs = {0.3, 0.6, 0.9};
        in.shininess = p.material.shininess;
        in.ambient = {0.1, 0.2, 0.3};
        in.model = s.model == LightingModel::Phong ? independent::Phong : independent::BlinnPhong;
        in.preserveHue = false;
        for (const Light& light : s.lights) {
            independent::Light L;
            if (auto* d = std::get_if<DirectionalLight>(&light.source)) {
                L.kind = independent::Directional;
                L.direction = {d->direction.x, d->direction.y, d->direction.z};
                L.intensity = {d->intensity.r, d->intensity.g, d->intensity.b};
            } else if (auto* pt = std::get_if<PointLight>(&light.source)) {
                L.kind = independent::Point;
                L.position = {pt->position.x, pt->position.y, pt->position.z};
                L.intensity = {pt->intensity.r, pt->intensity.g, pt->intensity.b};
                L.kc = 1;
                L.kl = 0.3;
                L.kq = 0.2;
            } else if (auto* sp = std::get_if<SpotLight>(&light.source)) {
                L.kind = independent::Spot;
                L.position = {sp->position.x, sp->position.y, sp->position.z};
                L.direction = {sp->axis.x, sp->axis.y, sp->axis.z};
                L.intensity = {2, 2, 2};
                L.kc = 1;
                L.kl = 0;
                L.kq = 0.1;
                L.cutoffDeg = 4;
                L.exponent = 5;
            }
            in.lights.push_back(L);
        }
        const ShadeResult core = shadeExplained(s, p);
        if (!close(core.total, independent::shade(in, m).total)) ++wrong;
    }
    return wrong;
}

}  // namespace

TEST_CASE("the unmutated independent model agrees with core on every case", "[mutations]") {
    CHECK(disagreements(independent::Mutation::None, 400) == 0);
}

TEST_CASE("every deliberately wrong formula is caught by the comparison", "[mutations]") {
    using M = independent::Mutation;
    for (M m : {M::NoClampOfNdotL, M::ReflectionSignFlipped, M::HalfVectorNotNormalised, M::SpotWithoutCutoff,
                M::AttenuationWithoutSquare, M::SpecularFromBehind, M::AmbientWithoutRd, M::SwappedColors}) {
        INFO("mutation " << int(m));
        CHECK(disagreements(m, 400) > 0);
    }
}
