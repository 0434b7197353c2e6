// ex03 Reflection vector: r = 2 (n·l) n − l. Reference: core's reflectAboutNormal (lighting_terms.hpp).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 n, l;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.vec3();
        l = u.vec3();
    }
};

class ReflectionChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex03"; }
    std::string generalHint() const override { return "r = 2 * dot(n, l) * n - l (l mirrored about n)"; }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1);
        return {
            cases::reflection("light straight above: r = n", up, up),
            cases::reflection("light at 45°: r is its mirror image", up, {1, 0, 1}),
            cases::reflection("light at 30° from the normal, tilted normal", {0, 1, 0}, {0.5, std::sqrt(3.0) / 2, 0}),
            cases::reflection("grazing light: r = -l", up, {0, 1, 0}, "with n·l = 0, r = 2·0·n − l = −l"),
            cases::reflection("light behind the surface: r uses the raw n·l", up, {0.6, 0, -0.8},
                              "r uses the raw n·l (no clamp): r = 2 (n·l) n − l is defined for every l"),
            cases::reflection("light straight below (l = -n): r = -n", up, -up, "n·l = −1: r = 2·(−1)·n − (−n) = −n"),
        };
    }

    Case randomCase(Random& random) const override {
        return cases::reflection("random", random.unitVector(), random.unitVector());
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = lightlab::reflectAboutNormal(in.n, in.l);
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], 1));
        return compareOutputs(
            exp, tol, got,
            [&] {
                const double nDotL = glm::dot(in.n, in.l);
                std::vector<Misconception> m;
                auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
                add("your r points the wrong way (you get -r): glm::reflect(I, N) expects the incoming direction "
                    "I pointing TOWARD the surface, our l points away from it. Use glm::reflect(-l, n) or 2 (n·l) n − "
                    "l",
                    in.l - 2.0 * nDotL * in.n);
                add("the factor 2 is missing: r = 2 (n·l) n − l", nDotL * in.n - in.l);
                add("r uses the raw n·l: clamping with max(0, ·) belongs to the lighting terms, not to r",
                    2.0 * std::max(0.0, nDotL) * in.n - in.l);
                add("the sign of l is wrong: r = 2 (n·l) n − l", 2.0 * nDotL * in.n + in.l);
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "n = " + formatVec(in.n) + ", l = " + formatVec(in.l) +
               "  (n·l = " + formatScalar(glm::dot(in.n, in.l)) + ")";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeReflectionChecks() { return std::make_unique<ReflectionChecks>(); }

}  // namespace lightlab::grading
