// ex08 Spot factor: 0 if cos α < cos Θ, else max(0, cos α)^n, cos α = axis · (−l).
// Reference: core's incidentAt(SpotLight, x) (lights/spot_light.hpp), its `emission`.
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lights/spot_light.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 axis, l;
    double cutoffDeg, exponent;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        axis = u.vec3();
        l = u.vec3();
        cutoffDeg = u.scalar();
        exponent = u.scalar();
    }
};

/// The spot factor core computes for a point x = 0 seeing the light at l (distance 1).
double reference(const Input& in) {
    lightlab::SpotLight spot;
    spot.position = in.l;
    spot.axis = in.axis;
    spot.cutoffDeg = in.cutoffDeg;
    spot.exponent = in.exponent;
    return lightlab::incidentAt<double>(spot, dvec3(0)).emission;
}

double powZeroOne(double b, double p) { return p == 0 ? 1.0 : (b <= 0 ? 0.0 : std::pow(b, p)); }

class SpotChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex08"; }
    std::string generalHint() const override {
        return "cos α = dot(axis, -l); 0 if cos α < cos(radians(Θ)) (unless Θ = 180°), else pow(max(0, cos α), n)";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 down(0, 0, -1), y(0, 1, 0);
        // The spot shines down (axis = −z); a point below it sees the light along l = +z rotated by α.
        auto lAt = [&](double alphaDeg) { return rotate(dvec3(0, 0, 1), y, alphaDeg); };
        return {
            cases::spot(
                "straight along the axis (α = 0)", down, lAt(0), 30, 20,
                "along the axis cos α = 1: the factor is 1. α is measured from −l, the direction the light travels"),
            cases::spot("inside the cone, α = 20°, Θ = 30°, n = 2", down, lAt(20), 30, 2),
            cases::spot("outside the cone, α = 40°, Θ = 30°", down, lAt(40), 30, 2,
                        "outside the cone (cos α < cos Θ) the factor is 0"),
            cases::spot("just inside a narrow cone, α = 9°, Θ = 10°, n = 50", down, lAt(9), 10, 50),
            cases::spot("hard-edged cone, n = 0, α = 25°, Θ = 30°", down, lAt(25), 30, 0,
                        "n = 0: inside the cone the factor is 1"),
            cases::spot("Θ = 180°, n = 0: a point light, even straight behind it", down, lAt(180), 180, 0,
                        "Θ = 180° lights every direction; with n = 0 the factor is 1 everywhere"),
            cases::spot("Θ = 180°, n = 1, sideways (α = 100°)", down, lAt(100), 180, 1,
                        "inside the cone the factor is max(0, cos α)^n: 0 for cos α < 0"),
            cases::spot("wide cone Θ = 120°, α = 110°, odd n = 3", down, lAt(110), 120, 3,
                        "cos α < 0 inside a wide cone: clamp with max(0, cos α) before the power"),
            cases::spot("tilted axis", glm::normalize(dvec3(0.3, -0.4, -1)), glm::normalize(dvec3(-0.1, 0.5, 1)), 45,
                        8),
            // The cutoff's boundary from both sides (0.1° is 9e-4 in cos α, far above float's error),
            // a cone of Θ = 90° at α = 90° (cos α = 0 exactly), exponents that are not integers.
            cases::spot("just inside the edge, α = 29.9°, Θ = 30°, n = 2", down, lAt(29.9), 30, 2,
                        "just inside the cone: cos^n α, not 0"),
            cases::spot("just outside the edge, α = 30.1°, Θ = 30°, n = 2", down, lAt(30.1), 30, 2,
                        "just outside the cone: 0"),
            cases::spot("Θ = 90°, α = 90° (cos α = 0), n = 2", down, {1, 0, 0}, 90, 2,
                        "at the edge of a 90° cone cos α = 0: the factor is 0"),
            cases::spot("non-integer n = 2.5, α = 20°, Θ = 45°", down, lAt(20), 45, 2.5,
                        "n need not be an integer: pow takes a float exponent"),
            cases::spot("n = 0.5 (below 1), α = 40°, Θ = 60°", down, lAt(40), 60, 0.5),
        };
    }

    Case randomCase(Random& random) const override {
        for (;;) {
            const dvec3 axis = random.unitVector();
            // Most points in front of the spot, some anywhere.
            const dvec3 l = random.chance(0.7) ? random.inHemisphere(-axis) : random.unitVector();
            const double cutoff = random.chance(0.1) ? 180.0 : f32(random.uniform(5, 170));
            const double exponent =
                random.chance(0.4) ? double(std::vector<int>{0, 1, 2, 5, 10, 50}[std::size_t(random.integer(0, 5))])
                                   : random.uniform(0, 64);
            // Away from the cone's edge, where float and double may decide differently.
            if (cutoff < 180 && std::abs(glm::dot(axis, -l) - std::cos(cutoff * M_PI / 180)) < 2e-4) continue;
            return cases::spot("random", axis, l, cutoff, exponent);
        }
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const double expected = reference(in);
        const double cosAlpha = glm::dot(in.axis, -in.l);
        const double tol =
            floatTolerance(expected, 1) + (expected > 0 ? powerTolerance(cosAlpha, in.exponent, 1e-5) : 0.0);
        return compareOutputs(
            {expected}, {tol}, got,
            [&] {
                const double cosCutoff = std::cos(in.cutoffDeg * M_PI / 180);
                const bool all = in.cutoffDeg >= 180;
                auto factor = [&](double cosA, double cosT, bool everywhere) {
                    return (!everywhere && cosA < cosT) ? 0.0 : powZeroOne(cosA, in.exponent);
                };
                const double cosAlphaFromL = glm::dot(in.axis, in.l);
                std::vector<Misconception> m{
                    {"α is the angle between the spot axis and −l (the light travels from the light to the point); you "
                     "used l",
                     {factor(cosAlphaFromL, cosCutoff, all)}},
                    {"std::cos takes radians: convert Θ with glm::radians (or · π / 180) before taking its cosine",
                     {factor(cosAlpha, std::cos(in.cutoffDeg), false)}},
                    {"inside the cone the intensity falls off as cos^n α: you returned 1",
                     {factor(cosAlpha, cosCutoff, all) > 0 ? 1.0 : 0.0}},
                    {"you returned cos α: the falloff is cos^n α, raise it to the exponent n",
                     {(!all && cosAlpha < cosCutoff) ? 0.0 : std::max(0.0, cosAlpha)}},
                    {"Θ is the angle from the axis to the cone's edge (the half opening angle): compare cos α with cos "
                     "Θ, not cos(Θ/2)",
                     {factor(cosAlpha, std::cos(in.cutoffDeg * M_PI / 360), all)}},
                    {"the test is reversed: the factor is 0 OUTSIDE the cone (cos α < cos Θ)",
                     {(all || cosAlpha >= cosCutoff) ? 0.0 : powZeroOne(cosAlpha, in.exponent)}},
                    {"clamp cos α with max(0, ·) before the power",
                     {(!all && cosAlpha < cosCutoff) ? 0.0 : std::pow(cosAlpha, in.exponent)}},
                    {"n is an exponent: max(0, cos α)^n, not a factor",
                     {(!all && cosAlpha < cosCutoff) ? 0.0 : std::max(0.0, cosAlpha) * in.exponent}},
                    {"Θ = 180° lights every direction, even straight behind the spot",
                     {all && cosAlpha <= -1 + 1e-9 ? 0.0 : expected}},
                };
                // Detectable only where n has a fraction (edge cases and most random inputs).
                const double whole = std::trunc(in.exponent);
                if (in.exponent != whole) {
                    const double cut = (!all && cosAlpha < cosCutoff) ? 0.0 : powZeroOne(cosAlpha, whole);
                    m.push_back({"the exponent is a float: you cut n to an integer (" + formatScalar(in.exponent) +
                                     " became " + formatScalar(whole) + "); pass it to pow as it is",
                                 {cut}});
                }
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        const double cosAlpha = glm::dot(in.axis, -in.l);
        return "axis = " + formatVec(in.axis) + ", l = " + formatVec(in.l) + ", Θ = " + formatScalar(in.cutoffDeg) +
               "°, n = " + formatScalar(in.exponent) + "  (cos α = axis·(−l) = " + formatScalar(cosAlpha) +
               ", α = " + formatScalar(std::acos(std::clamp(cosAlpha, -1.0, 1.0)) * 180 / M_PI) + "°)";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeSpotChecks() { return std::make_unique<SpotChecks>(); }

}  // namespace lightlab::grading
