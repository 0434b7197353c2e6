// ex12 Match Blinn-Phong q to Phong p at half maximum (l, n, e in one plane).
// Reference: solved numerically with core's own factors (lighting_terms.hpp): bisection for the angle
// δ½ where phongSpecularFactor falls to 1/2, then for the q where blinnPhongSpecularFactor at the same
// eye is 1/2. It shares no formula with the closed form the exercise asks for.
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

double input(const Case& c) {
    Unpack u(c.in);
    return u.scalar();
}

/// The plane setup: n = +z, l 40° from n; e turned by δ from the mirror direction r toward l.
struct PlaneSetup {
    dvec3 n{0, 0, 1}, l = fromZenith(40);
    dvec3 r = lightlab::reflectAboutNormal(n, l);
    dvec3 eyeAt(double deltaDeg) const { return rotate(r, {0, 1, 0}, deltaDeg); }  // toward l (+x)
    double phong(double deltaDeg, double p) const {
        return lightlab::phongSpecularFactor(glm::dot(n, l), r, eyeAt(deltaDeg), p);
    }
    double blinn(double deltaDeg, double q) const {
        return lightlab::blinnPhongSpecularFactor(glm::dot(n, l), n, lightlab::halfVector(l, eyeAt(deltaDeg), n), q);
    }
};

double reference(double p) {
    if (p == 0) return 0;  // no highlight: both factors are 1 everywhere (the exercise's convention)
    const PlaneSetup setup;
    double lo = 0, hi = 90;  // the Phong factor falls from 1 at δ = 0 to 0 at δ = 90°
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        (setup.phong(mid, p) > 0.5 ? lo : hi) = mid;
    }
    const double halfWidth = (lo + hi) / 2;
    double qLo = 0, qHi = 1e7;  // the Blinn-Phong factor at δ½ falls as q grows
    for (int i = 0; i < 400; ++i) {
        const double mid = (qLo + qHi) / 2;
        (setup.blinn(halfWidth, mid) > 0.5 ? qLo : qHi) = mid;
    }
    return (qLo + qHi) / 2;
}

class MatchExponentChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex12"; }
    std::string generalHint() const override {
        return "δ½ = acos(2^(−1/p)) (where cos^p δ = 1/2), then q = ln(1/2) / ln(cos(δ½ / 2)); p = 0 gives 0";
    }

    std::vector<Case> edgeCases() const override {
        return {
            cases::matchExponent("p = 1 (a broad highlight: q ≈ 4.82, not 4)", 1,
                                 "for a broad highlight q is not 4p: match at half maximum"),
            cases::matchExponent("p = 10", 10),
            cases::matchExponent("p = 100 (narrow: close to, but not exactly, 4p)", 100),
            cases::matchExponent("p = 0.5", 0.5),
            cases::matchExponent("p = 0: no highlight, q = 0", 0, "p = 0 means no highlight at all: return 0"),
            cases::matchExponent("p = 300", 300),
            // Non-integer exponents (0.5 above is the lower end of the range, 300 the upper one).
            cases::matchExponent("non-integer p = 2.5", 2.5),
            cases::matchExponent("non-integer p = 37.75", 37.75),
        };
    }

    Case randomCase(Random& random) const override {
        return cases::matchExponent("random", std::exp(random.uniform(std::log(0.5), std::log(300.0))));
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const double p = input(c);
        const double expected = reference(p);
        // A float computation of ln(cos(δ½/2)) near 1 loses digits for large p: 1e-3 relative covers
        // p ≤ 300 with float inside (tested with such a solution), while 4p is 2 % off at p = 10.
        const double tol = 1e-3 * std::abs(expected) + 1e-6;
        return compareOutputs(
            {expected}, {tol}, got,
            [&] {
                return std::vector<Misconception>{
                    {"4p is only the limit for a very narrow highlight (small angles): match the half-maximum width "
                     "exactly",
                     {4 * p}},
                    {"the angle between n and h is half the angle between r and e, but cos(δ/2) falls slower than cos "
                     "δ by "
                     "more than a factor 2 in the exponent: q ≈ 4p for large p",
                     {2 * p}},
                    {"the exponents differ: Blinn-Phong needs a larger q than Phong's p for the same highlight", {p}},
                    {"you inverted the ratio: q is about 4 times p, not p / 4", {p / 4}},
                };
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override { return "p = " + formatScalar(input(c)); }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeMatchExponentChecks() { return std::make_unique<MatchExponentChecks>(); }

}  // namespace lightlab::grading
