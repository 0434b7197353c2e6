// ex04 Phong specular: r_s ∘ I · [n·l > 0] · max(0, r·e)^p. Reference: core's reflectAboutNormal and
// phongSpecularFactor (lighting_terms.hpp).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"
#include "specular_common.hpp"

namespace lightlab::grading {

namespace {

class PhongChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex04"; }
    std::string generalHint() const override {
        return "specular = rs * I * pow(max(0, dot(r, e)), p) with r = 2 (n·l) n − l, and black when n·l <= 0";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rs(0.9, 0.8, 0.7), I(1, 1, 1);
        const dvec3 l = fromZenith(40), r = fromZenith(-40), y(0, 1, 0);
        return {
            cases::phong("eye exactly along r (r·e = 1)", up, l, r, rs, I, 32, "with e = r the result is rs * I"),
            cases::phong("eye 10° away from r, p = 20", up, l, rotate(r, y, 10), rs, I, 20),
            cases::phong("eye 25° away from r, p = 3", up, l, rotate(r, y, -25), {1, 0.5, 0.2}, {0.5, 1, 2}, 3,
                         "the product is per channel: rs * I"),
            cases::phong("light behind the surface, eye near its mirror direction", up, fromZenith(120),
                         fromZenith(-70), rs, I, 8, "no specular from a light behind the surface: black when n·l <= 0"),
            cases::phong("grazing light (n·l = 0)", up, {1, 0, 0}, fromZenith(-50), rs, I, 4,
                         "n·l = 0: the light does not reach the front, black"),
            cases::phong("eye on the far side (r·e < 0), odd p = 3", up, l, fromZenith(80), rs, I, 3,
                         "r·e < 0 gives 0: clamp r·e with max(0, ·) before the power"),
            cases::phong("p = 0 with r·e < 0: pow(0, 0) = 1", up, l, fromZenith(80), rs, I, 0,
                         "with p = 0 every light in front gives rs * I: max(0, r·e)^0 = 1 (pow(0, 0) = 1)"),
            cases::phong("p = 0 with r·e > 0", up, l, rotate(r, y, 30), rs, I, 0),
            cases::phong("large p = 500 near the peak", up, l, rotate(r, y, 1), rs, I, 500,
                         "large exponents must stay finite: pow(max(0, r·e), p)"),
            cases::phong("tilted normal", glm::normalize(dvec3(0.3, 0.2, 1)), glm::normalize(dvec3(-0.5, 0.4, 1)),
                         glm::normalize(dvec3(0.6, -0.1, 1)), rs, I, 12),
            // The boundaries of the gate [n·l > 0] and of the clamp max(0, r·e): r·e = 0 exactly
            // (e ⟂ r: both have y = 0 except e), the gate at n·l = 0 with p = 0, where only the gate
            // gives 0; exponents that are not integers; the light opposite the eye (l = −e).
            cases::phong("r·e = 0 exactly, p = 5", up, l, y, rs, I, 5, "r·e = 0: max(0, r·e)^5 = 0"),
            cases::phong("r·e = 0 exactly, p = 0: pow(0, 0) = 1", up, l, y, rs, I, 0,
                         "with p = 0 every light in front gives rs * I, also where r·e = 0"),
            cases::phong("grazing light (n·l = 0) with p = 0", up, {1, 0, 0}, fromZenith(-50), rs, I, 0,
                         "the gate [n·l > 0] is strict: a grazing light gives black even with p = 0"),
            cases::phong("non-integer p = 2.5", up, l, rotate(r, y, 20), rs, I, 2.5,
                         "p need not be an integer: pow takes a float exponent"),
            cases::phong("p = 0.5 (below 1)", up, l, rotate(r, y, 35), rs, I, 0.5),
            cases::phong("light opposite the eye (l = -e)", up, l, -l, rs, I, 4,
                         "with e = −l, r·e = −(2 (n·l)² − 1) < 0 here: black"),
        };
    }

    Case randomCase(Random& random) const override { return randomSpecularCase(random, SpecularModel::Phong); }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        return judgeSpecular(c, got, SpecularModel::Phong, c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override { return describeSpecularInput(c, SpecularModel::Phong); }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makePhongChecks() { return std::make_unique<PhongChecks>(); }

}  // namespace lightlab::grading
