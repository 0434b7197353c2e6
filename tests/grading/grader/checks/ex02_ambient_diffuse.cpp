// ex02 Ambient + diffuse: r_d ∘ I_a + r_d ∘ I · max(0, n·l). Reference: core's lambertFactor and
// the ambient term of the explained path (shade_explained.cpp: r_d ∘ I_a).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/color.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 n, l, rd, Ia, I;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.vec3();
        l = u.vec3();
        rd = u.vec3();
        Ia = u.vec3();
        I = u.vec3();
    }
};

lightlab::Color color(const dvec3& v) { return {v.x, v.y, v.z}; }

dvec3 reference(const Input& in) {
    const lightlab::Color c =
        color(in.rd) * color(in.Ia) + color(in.rd) * color(in.I) * lightlab::lambertFactor(glm::dot(in.n, in.l));
    return {c.r, c.g, c.b};
}

class AmbientDiffuseChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex02"; }
    std::string generalHint() const override { return "result = rd * Ia + rd * I * max(0, dot(n, l))"; }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rd(0.7, 0.4, 0.2), Ia(0.1, 0.1, 0.15), I(1, 0.9, 0.8);
        return {
            cases::ambientDiffuse("light straight above", up, up, rd, Ia, I),
            cases::ambientDiffuse("light behind the surface: the ambient term stays", up, {0.6, 0, -0.8}, rd, Ia, I,
                                  "the ambient term does not depend on the light: r_d ∘ I_a remains"),
            cases::ambientDiffuse("no light (I = 0): exactly the ambient term", up, {0, 0.6, 0.8}, rd, Ia, {0, 0, 0},
                                  "with I = 0 the result is rd * Ia"),
            cases::ambientDiffuse("coloured ambient light", {1, 0, 0}, {0.8, 0.6, 0}, rd, {0.3, 0.05, 0.2}, I,
                                  "the ambient light is reflected with the diffuse colour: rd * Ia"),
            cases::ambientDiffuse("grazing light", up, {0, 1, 0}, rd, Ia, I),
            // The clamp's boundary from both sides (ex01's, with the ambient term on top).
            cases::ambientDiffuse("just in front of grazing (n·l ≈ 0.0009)", up, fromZenith(89.95), rd, Ia, I),
            cases::ambientDiffuse("just behind grazing (n·l ≈ -0.0009)", up, fromZenith(90.05), rd, Ia, I,
                                  "a light barely behind adds nothing; the ambient term remains"),
        };
    }

    Case randomCase(Random& random) const override {
        return cases::ambientDiffuse("random", random.unitVector(), random.unitVector(), random.color(0, 1),
                                     random.color(0, 0.5), random.color(0, 3));
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = reference(in);
        const double scale = glm::length(in.rd * in.I) + glm::length(in.rd * in.Ia);
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], scale));
        return compareOutputs(
            exp, tol, got,
            [&] {
                const double nDotL = glm::dot(in.n, in.l), lambert = std::max(0.0, nDotL);
                const dvec3 ambient = in.rd * in.Ia, diffuse = in.rd * in.I * lambert;
                std::vector<Misconception> m;
                auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
                add("the ambient term is r_d ∘ I_a: multiply Ia by the diffuse colour rd", in.Ia + diffuse);
                add("the ambient term does not depend on the light: keep rd * Ia also when the light is behind the "
                    "surface",
                    nDotL > 0 ? ambient + diffuse : dvec3(0));
                add("you left out the ambient term rd * Ia", diffuse);
                add("you did not clamp n·l: a light behind the surface adds nothing (max(0, n·l)), it does not darken",
                    ambient + in.rd * in.I * nDotL);
                add("the ambient term is not scaled by n·l: only the diffuse term is",
                    (in.Ia + in.I) * in.rd * lambert);
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "n = " + formatVec(in.n) + ", l = " + formatVec(in.l) + ", rd = " + formatVec(in.rd) +
               ", Ia = " + formatVec(in.Ia) + ", I = " + formatVec(in.I) +
               "  (n·l = " + formatScalar(glm::dot(in.n, in.l)) + ")";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeAmbientDiffuseChecks() { return std::make_unique<AmbientDiffuseChecks>(); }

}  // namespace lightlab::grading
