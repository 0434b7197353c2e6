// ex10 The full model over several lights:
//   I = r_d ∘ I_a + Σ_j f_j ∘ (r_d max(0, n·l_j) + r_s S_j).
// Reference: core's explained path, shadeExplainedWithEye (shade_explained.hpp), on a scene whose
// lights are directional lights with direction l_j and intensity f_j (they deliver exactly f_j along l_j).
#include <cmath>
#include <utility>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct LightInput {
    dvec3 l, f;
};

struct Input {
    dvec3 n, e, rd, rs, Ia;
    double shininess = 0;
    int model = 0;
    std::vector<LightInput> lights;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.vec3();
        e = u.vec3();
        rd = u.vec3();
        rs = u.vec3();
        shininess = u.scalar();
        model = u.integer();
        Ia = u.vec3();
        lights.resize(std::size_t(u.integer()));
        for (LightInput& light : lights) {
            light.l = u.vec3();
            light.f = u.vec3();
        }
    }
};

lightlab::Color color(const dvec3& v) { return {v.x, v.y, v.z}; }
dvec3 vec(const lightlab::Color& c) { return {c.r, c.g, c.b}; }

const char* modelName(int model) { return model == 0 ? "Lambert" : (model == 1 ? "Phong" : "Blinn-Phong"); }

dvec3 reference(const Input& in) {
    lightlab::Scene scene;
    scene.model = in.model == 0
                      ? lightlab::LightingModel::Lambert
                      : (in.model == 1 ? lightlab::LightingModel::Phong : lightlab::LightingModel::BlinnPhong);
    scene.ambient = color(in.Ia);
    for (std::size_t j = 0; j < in.lights.size(); ++j) {
        lightlab::DirectionalLight directional;
        directional.direction = in.lights[j].l;
        directional.intensity = color(in.lights[j].f);
        scene.lights.push_back({"light" + std::to_string(j), directional, true, {}});
    }
    lightlab::SurfacePointT<double> point;
    point.n = in.n;
    point.material.diffuse = color(in.rd);
    point.material.specular = color(in.rs);
    point.material.shininess = in.shininess;
    return vec(lightlab::shadeExplainedWithEye(scene, point, in.e).total);
}

double clampedPow(double b, double p) { return p == 0 ? 1.0 : (b <= 0 ? 0.0 : std::pow(b, p)); }

/// The model with some of its rules changed, for the misconceptions.
struct Variant {
    bool ambientPerLight = false, specularFromBehind = false, specularWithoutF = false, swapModels = false;
    bool specularInLambert = false, ambientWithoutRd = false, noAmbient = false, diffuseUnclamped = false;
};

dvec3 evaluate(const Input& in, const Variant& v) {
    dvec3 ambient = v.ambientWithoutRd ? in.Ia : in.rd * in.Ia;
    if (v.noAmbient) ambient = dvec3(0);
    dvec3 total = v.ambientPerLight && !in.lights.empty() ? dvec3(0) : ambient;
    int model = in.model;
    if (v.swapModels && model != 0) model = 3 - model;
    if (v.specularInLambert && model == 0) model = 1;
    for (const LightInput& light : in.lights) {
        if (v.ambientPerLight) total += ambient;
        const double nDotL = glm::dot(in.n, light.l);
        const double lambert = v.diffuseUnclamped ? nDotL : std::max(0.0, nDotL);
        dvec3 term = light.f * in.rd * lambert;
        if (model != 0 && (nDotL > 0 || v.specularFromBehind)) {
            const double base = model == 1 ? glm::dot(lightlab::reflectAboutNormal(in.n, light.l), in.e)
                                           : glm::dot(in.n, lightlab::halfVector(light.l, in.e, in.n));
            term += (v.specularWithoutF ? dvec3(1) : light.f) * in.rs * clampedPow(base, in.shininess);
        }
        if (nDotL > 0 || v.specularFromBehind || v.diffuseUnclamped) total += term;
    }
    return total;
}

class FullModelChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex10"; }
    std::string generalHint() const override {
        return "start from rd * Ia once, then for every light in front (n·l > 0) add f_j * (rd * n·l + rs * S_j), "
               "S_j the model's specular factor (0 for Lambert)";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rd(0.6, 0.4, 0.3), rs(0.5, 0.5, 0.5), Ia(0.1, 0.1, 0.12), e = fromZenith(-30);
        const std::vector<std::pair<dvec3, dvec3>> two{{fromZenith(30), {0.8, 0.8, 0.7}},
                                                       {fromZenith(-60), {0.3, 0.2, 0.6}}};
        const std::vector<std::pair<dvec3, dvec3>> three{{fromZenith(20), {0.5, 0.5, 0.5}},
                                                         {fromZenith(120), {2, 2, 2}},
                                                         {glm::normalize(dvec3(0, 0.5, 1)), {0.2, 0.4, 0.1}}};
        return {
            cases::fullModel("no lights: only the ambient term", up, e, rd, rs, 16, 2, Ia, {},
                             "no lights: the result is rd * Ia"),
            cases::fullModel("one light, Lambert model", up, e, rd, rs, 16, 0, Ia, {{fromZenith(30), {1, 1, 1}}},
                             "the Lambert model has no specular term"),
            cases::fullModel("two lights, Phong", up, e, rd, rs, 16, 1, Ia, two,
                             "the ambient term is added once, the lights' terms summed"),
            cases::fullModel("two lights, Blinn-Phong", up, e, rd, rs, 16, 2, Ia, two),
            cases::fullModel("three lights, one behind the surface, Phong", up, fromZenith(-10), rd, rs, 8, 1, Ia,
                             three, "a light behind the surface adds neither diffuse nor specular"),
            cases::fullModel("three lights, one behind the surface, Blinn-Phong", up, fromZenith(-10), rd, rs, 8, 2, Ia,
                             three, "a light behind the surface adds neither diffuse nor specular"),
            cases::fullModel("shininess 0", up, e, rd, rs, 0, 1, Ia, two, "p = 0: S_j = 1 for every light in front"),
            cases::fullModel("coloured lights and coloured specular", glm::normalize(dvec3(0.2, -0.3, 1)),
                             glm::normalize(dvec3(-0.4, 0.1, 1)), {0.9, 0.2, 0.1}, {0.2, 0.6, 1.0}, 40, 2,
                             {0.05, 0.02, 0.1},
                             {{glm::normalize(dvec3(0.5, 0.2, 1)), {1.5, 0.3, 0.2}},
                              {glm::normalize(dvec3(-0.2, 0.6, 1)), {0.1, 0.9, 1.4}}}),
            // The gates' boundaries inside the sum: a grazing light (n·l = 0 exactly) with p = 0, where
            // only the gate keeps its specular out; a light opposite the eye (l = −e: h is ex05's limit in
            // Blinn-Phong, r·e < 0 in Phong); r·e = 0 exactly; a non-integer exponent.
            cases::fullModel("a grazing light (n·l = 0) with p = 0, Phong", up, e, rd, rs, 0, 1, Ia,
                             {{fromZenith(30), {0.8, 0.8, 0.7}}, {{1, 0, 0}, {1, 1, 1}}},
                             "a grazing light (n·l = 0) adds nothing, not even with p = 0: the gate is n·l > 0"),
            cases::fullModel("a grazing light (n·l = 0) with p = 0, Blinn-Phong", up, e, rd, rs, 0, 2, Ia,
                             {{{0, 1, 0}, {1, 1, 1}}, {fromZenith(-45), {0.5, 0.6, 0.7}}},
                             "a grazing light (n·l = 0) adds nothing, not even with p = 0: the gate is n·l > 0"),
            cases::fullModel("a light opposite the eye (l = -e, eye below), Blinn-Phong", up, fromZenith(130), rd, rs,
                             6, 2, Ia, {{fromZenith(20), {1, 1, 1}}, {-fromZenith(130), {0.6, 0.5, 0.4}}},
                             "l = −e: h is ex05's limit (n − (n·l) l) / |n − (n·l) l|"),
            cases::fullModel("a light opposite the eye (l = -e, eye below), Phong", up, fromZenith(130), rd, rs, 6, 1,
                             Ia, {{-fromZenith(130), {0.6, 0.5, 0.4}}}),
            cases::fullModel("r·e = 0 exactly, Phong", up, {0, 1, 0}, rd, rs, 8, 1, Ia, {{fromZenith(40), {1, 1, 1}}},
                             "r·e = 0: the specular term is 0, the diffuse one remains"),
            cases::fullModel("non-integer p = 2.5, Blinn-Phong", up, e, rd, rs, 2.5, 2, Ia, two,
                             "p need not be an integer: pow takes a float exponent"),
        };
    }

    Case randomCase(Random& random) const override {
        const dvec3 n = random.unitVector();
        const dvec3 e = random.chance(0.85) ? random.inHemisphere(n) : random.unitVector();
        std::vector<std::pair<dvec3, dvec3>> lights;
        const int count = random.integer(0, 4);
        while (int(lights.size()) < count) {
            const dvec3 l = random.chance(0.75) ? random.inHemisphere(n) : random.unitVector();
            // Away from the gate n·l = 0 and from l = −e (see ex04, ex05).
            if (std::abs(glm::dot(n, l)) < 1e-3 || glm::length(l + e) < 0.05) continue;
            lights.push_back({l, random.color(0, 2)});
        }
        const double shininess = random.chance(0.5)
                                     ? double(std::vector<int>{0, 1, 4, 16, 64}[std::size_t(random.integer(0, 4))])
                                     : random.uniform(0.5, 120);
        return cases::fullModel("random", n, e, random.color(0, 1), random.color(0, 1), shininess, random.integer(0, 2),
                                random.color(0, 0.3), lights);
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = reference(in);
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) {
            double scale = in.rd[i] * in.Ia[i], powerTol = 0;
            for (const LightInput& light : in.lights) {
                scale += light.f[i] * (in.rd[i] + in.rs[i]);
                if (in.model != 0 && glm::dot(in.n, light.l) > 0) {
                    const double base = in.model == 1 ? glm::dot(lightlab::reflectAboutNormal(in.n, light.l), in.e)
                                                      : glm::dot(in.n, lightlab::halfVector(light.l, in.e, in.n));
                    powerTol += light.f[i] * in.rs[i] * powerTolerance(base, in.shininess, 1e-5);
                }
            }
            tol.push_back(floatTolerance(expected[i], scale) + powerTol);
        }
        return compareOutputs(
            exp, tol, got,
            [&] {
                std::vector<Misconception> m;
                auto add = [&](std::string hint, const Variant& v) {
                    const dvec3 value = evaluate(in, v);
                    m.push_back({std::move(hint), {value.x, value.y, value.z}});
                };
                Variant v;
                v.ambientPerLight = true;
                add("add the ambient term rd * Ia once, not once per light", v);
                v = {};
                v.specularFromBehind = true;
                add("specular from a light behind the surface: skip every light with n·l <= 0", v);
                v = {};
                v.specularWithoutF = true;
                add("the specular term is multiplied by what the light delivers too: f_j * rs * S_j", v);
                v = {};
                v.swapModels = true;
                add(std::string("the model is ") + modelName(in.model) +
                        ": you used the other specular factor "
                        "(Phong: max(0, r·e)^p, Blinn-Phong: max(0, n·h)^p)",
                    v);
                v = {};
                v.specularInLambert = true;
                add("the Lambert model has no specular term: ambient + diffuse only", v);
                v = {};
                v.ambientWithoutRd = true;
                add("the ambient term is rd * Ia (the surface reflects the ambient light with its diffuse colour)", v);
                v = {};
                v.noAmbient = true;
                add("you left out the ambient term rd * Ia", v);
                v = {};
                v.diffuseUnclamped = true;
                add("a light behind the surface must not darken it: max(0, n·l), and no term at all for n·l <= 0", v);
                Input swapped = in;
                std::swap(swapped.rd, swapped.rs);
                const dvec3 withSwapped = evaluate(swapped, {});
                m.push_back({"you swapped rd and rs: the diffuse and the ambient terms use rd, the specular term rs",
                             {withSwapped.x, withSwapped.y, withSwapped.z}});
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        std::string s = std::string("model ") + modelName(in.model) + ", n = " + formatVec(in.n) +
                        ", e = " + formatVec(in.e) + ", rd = " + formatVec(in.rd) + ", rs = " + formatVec(in.rs) +
                        ", p = " + formatScalar(in.shininess) + ", Ia = " + formatVec(in.Ia) + ", " +
                        std::to_string(in.lights.size()) + " light(s)";
        for (std::size_t j = 0; j < in.lights.size(); ++j)
            s += "; light " + std::to_string(j) + ": l = " + formatVec(in.lights[j].l) +
                 ", f = " + formatVec(in.lights[j].f) + " (n·l = " + formatScalar(glm::dot(in.n, in.lights[j].l)) + ")";
        return s;
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeFullModelChecks() { return std::make_unique<FullModelChecks>(); }

}  // namespace lightlab::grading
