// ex01 Lambert diffuse: r_d ∘ I · max(0, n·l). Reference: core's lambertFactor (lighting_terms.hpp).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 n, l, rd, I;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.vec3();
        l = u.vec3();
        rd = u.vec3();
        I = u.vec3();
    }
};

dvec3 reference(const Input& in) { return in.rd * in.I * lightlab::lambertFactor(glm::dot(in.n, in.l)); }

class LambertChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex01"; }
    std::string generalHint() const override {
        return "diffuse = rd * I * max(0, dot(n, l)): per channel, clamped at 0";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rd(0.8, 0.5, 0.2), I(1, 0.9, 0.8);
        return {
            cases::lambert("light straight above (n·l = 1)", up, up, rd, I, "with n·l = 1 the result is rd * I"),
            cases::lambert("light at 60° (n·l = 0.5)", up, {std::sqrt(3.0) / 2, 0, 0.5}, rd, I),
            cases::lambert("light behind the surface (n·l = -0.6)", up, {0.8, 0, -0.6}, rd, I,
                           "a light behind the surface must give black: max(0, n·l)"),
            cases::lambert("grazing light (n·l = 0)", up, {1, 0, 0}, rd, I, "n·l = 0 gives black"),
            cases::lambert("light straight below (n·l = -1)", up, -up, rd, I, "a light behind the surface gives black"),
            cases::lambert("coloured light on a coloured surface", {0, 1, 0}, {0, 0.6, 0.8}, {0.2, 0.9, 0.4},
                           {2, 0.5, 1}, "the product is per channel: rd * I"),
            cases::lambert("black light", up, {0, 0.6, 0.8}, rd, {0, 0, 0}),
            // The clamp's boundary from both sides: a threshold above 0 or a missing clamp shows here.
            cases::lambert("just in front of grazing (n·l ≈ 0.0009)", up, fromZenith(89.95), rd, I,
                           "a light barely in front still lights: rd * I * n·l, small but not 0"),
            cases::lambert("just behind grazing (n·l ≈ -0.0009)", up, fromZenith(90.05), rd, I,
                           "a light barely behind the surface gives black"),
        };
    }

    Case randomCase(Random& random) const override {
        // Diffuse is continuous in n·l, so no input needs to be avoided.
        return cases::lambert("random", random.unitVector(), random.unitVector(), random.color(0, 1),
                              random.color(0, 3));
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = reference(in);
        const double scale = glm::length(in.rd * in.I);
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], scale));
        return compareOutputs(
            exp, tol, got,
            [&] {
                const double nDotL = glm::dot(in.n, in.l);
                std::vector<Misconception> m;
                auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
                add("you did not clamp n·l: a light behind the surface (n·l < 0) must give black, use max(0, n·l)",
                    in.rd * in.I * nDotL);
                add("you took |n·l|: a light behind the surface gives 0 (max(0, n·l)), not its mirror image",
                    in.rd * in.I * std::abs(nDotL));
                add("you left out the diffuse colour rd: diffuse = rd * I * max(0, n·l)", in.I * std::max(0.0, nDotL));
                add("you left out I, what the light delivers: diffuse = rd * I * max(0, n·l)",
                    in.rd * std::max(0.0, nDotL));
                add("your l points the wrong way: l already points from the surface TOWARD the light (you used -l)",
                    in.rd * in.I * std::max(0.0, -nDotL));
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "n = " + formatVec(in.n) + ", l = " + formatVec(in.l) + ", rd = " + formatVec(in.rd) +
               ", I = " + formatVec(in.I) + "  (n·l = " + formatScalar(glm::dot(in.n, in.l)) + ")";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeLambertChecks() { return std::make_unique<LambertChecks>(); }

}  // namespace lightlab::grading
