// ex06 Blinn-Phong specular: r_s ∘ I · [n·l > 0] · max(0, n·h)^q. Reference: core's halfVector and
// blinnPhongSpecularFactor (lighting_terms.hpp).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab_grading/case_builders.hpp"
#include "specular_common.hpp"

namespace lightlab::grading {

namespace {

class BlinnPhongChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex06"; }
    std::string generalHint() const override {
        return "specular = rs * I * pow(max(0, dot(n, h)), q) with h = normalize(l + e), and black when n·l <= 0";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rs(0.9, 0.8, 0.7), I(1, 1, 1), y(0, 1, 0);
        const dvec3 l = fromZenith(40), r = fromZenith(-40);
        return {
            cases::blinnPhong("eye along the mirror direction (h = n)", up, l, r, rs, I, 64,
                              "with h = n the result is rs * I"),
            cases::blinnPhong("eye 20° away from the mirror direction, q = 40", up, l, rotate(r, y, 20), rs, I, 40),
            cases::blinnPhong("coloured, q = 5", up, l, rotate(r, y, -30), {1, 0.5, 0.2}, {0.5, 1, 2}, 5,
                              "the product is per channel: rs * I"),
            cases::blinnPhong("light behind the surface, eye above it", up, fromZenith(110), fromZenith(-60), rs, I, 8,
                              "no specular from a light behind the surface: black when n·l <= 0"),
            cases::blinnPhong("grazing light (n·l = 0)", up, {1, 0, 0}, fromZenith(-30), rs, I, 4,
                              "n·l = 0: the light does not reach the front, black"),
            cases::blinnPhong("eye below the surface, h below it too, odd q = 3", up, fromZenith(70), {0, 0, -1}, rs, I,
                              3, "n·h < 0 gives 0: clamp n·h with max(0, ·) before the power"),
            cases::blinnPhong("q = 0: pow(0, 0) = 1", up, fromZenith(70), {0, 0, -1}, rs, I, 0,
                              "with q = 0 every light in front gives rs * I (pow(0, 0) = 1)"),
            cases::blinnPhong("large q = 800 near the peak", up, l, rotate(r, y, 2), rs, I, 800,
                              "large exponents must stay finite: pow(max(0, n·h), q)"),
            // The boundaries of the gate and of the clamp: n·h = 0 exactly (l + e = (1.2, 0, 0) ⟂ n),
            // the gate at n·l = 0 with q = 0, exponents that are not integers, and l = −e, where h is
            // ex05's limit (ex05 tests h itself; here it must reach the specular term too).
            cases::blinnPhong("n·h = 0 exactly, q = 5", up, {0.6, 0, 0.8}, {0.6, 0, -0.8}, rs, I, 5,
                              "n·h = 0: max(0, n·h)^5 = 0"),
            cases::blinnPhong("n·h = 0 exactly, q = 0: pow(0, 0) = 1", up, {0.6, 0, 0.8}, {0.6, 0, -0.8}, rs, I, 0,
                              "with q = 0 every light in front gives rs * I, also where n·h = 0"),
            cases::blinnPhong("grazing light (n·l = 0) with q = 0", up, {1, 0, 0}, fromZenith(-30), rs, I, 0,
                              "the gate [n·l > 0] is strict: a grazing light gives black even with q = 0"),
            cases::blinnPhong("non-integer q = 2.5", up, l, rotate(r, y, 25), rs, I, 2.5,
                              "q need not be an integer: pow takes a float exponent"),
            cases::blinnPhong("q = 0.5 (below 1)", up, l, rotate(r, y, 40), rs, I, 0.5),
            cases::blinnPhong("light opposite the eye (l = -e): h is ex05's limit", up, fromZenith(60), -fromZenith(60),
                              rs, I, 3, "l = −e: h = (n − (n·l) l) / |n − (n·l) l| (ex05), here n·h = sin 60°"),
        };
    }

    Case randomCase(Random& random) const override { return randomSpecularCase(random, SpecularModel::BlinnPhong); }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        return judgeSpecular(c, got, SpecularModel::BlinnPhong, c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        return describeSpecularInput(c, SpecularModel::BlinnPhong);
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeBlinnPhongChecks() { return std::make_unique<BlinnPhongChecks>(); }

}  // namespace lightlab::grading
