// ex05 Half vector: h = (l + e) / |l + e|, and its limit when l = −e. Reference: core's halfVector
// (lighting_terms.hpp), which defines the limit: the unit vector perpendicular to l closest to n, and
// any perpendicular of l when n ∥ l too.
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 l, e, n;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        l = u.vec3();
        e = u.vec3();
        n = u.vec3();
    }
    bool opposite() const { return glm::dot(l + e, l + e) <= 1e-12; }
    /// l = −e and n ∥ l: every perpendicular of l is a limit.
    bool anyPerpendicular() const { return opposite() && !lightlab::tryNormalize(dvec3(n - glm::dot(n, l) * l)); }
};

class HalfVectorChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex05"; }
    std::string generalHint() const override {
        return "h = (l + e) / |l + e|; when |l + e| < 1e-6 return (n - (n·l) l) normalized, or any perpendicular of l "
               "if that is zero too";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1);
        return {
            cases::halfVector("light and eye mirror images about n: h = n", fromZenith(35), fromZenith(-35), up),
            cases::halfVector("l = e: h = l", fromZenith(50), fromZenith(50), up),
            cases::halfVector("general directions", glm::normalize(dvec3(0.3, 0.5, 0.8)),
                              glm::normalize(dvec3(-0.7, 0.1, 0.7)), up),
            cases::halfVector("nearly opposite (|l + e| = 0.02)", fromZenith(60),
                              rotate(-fromZenith(60), {0, 1, 0}, 1.146), up,
                              "nearly opposite vectors still have a well-defined sum: normalize it"),
            cases::halfVectorOpposite("light and eye exactly opposite (l = -e), n 60° from l", fromZenith(60), up,
                                      "l = −e: |l + e| = 0, return the limit (n − (n·l) l) / |n − (n·l) l|"),
            cases::halfVectorOpposite("l = -e with the light behind the surface", fromZenith(130), up,
                                      "l = −e: |l + e| = 0, return the limit (n − (n·l) l) / |n − (n·l) l|"),
            cases::halfVectorOpposite("l = -e and n parallel to l: any perpendicular of l", up, up,
                                      "n ∥ l and l = −e: return any unit vector perpendicular to l"),
            // The degenerate test's boundary from above: |l + e| ≈ 1e-4 is far above 1e-6 and still
            // a sum to normalise (l + e is exact in float here: the components nearly cancel).
            cases::halfVector("very nearly opposite (|l + e| ≈ 1e-4)", fromZenith(60),
                              rotate(-fromZenith(60), {0, 1, 0}, 0.00573), up,
                              "|l + e| is small but above 1e-6: h = (l + e) / |l + e|, not the limit"),
            cases::halfVector("l perpendicular to e", {1, 0, 0}, {0, 0, 1}, up),
        };
    }

    Case randomCase(Random& random) const override {
        for (;;) {
            const dvec3 l = random.unitVector(), e = random.unitVector(), n = random.unitVector();
            // Kept away from the degenerate case, whose float and double thresholds may differ
            // (the edge cases test the case itself).
            if (glm::length(l + e) < 0.05) continue;
            return cases::halfVector("random", l, e, n);
        }
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = lightlab::halfVector(in.l, in.e, in.n);
        std::vector<double> exp, tol;
        push(exp, expected);
        if (in.anyPerpendicular() && got.size() == 3) {
            // Every unit vector perpendicular to l is right: compare that property, not the components.
            const dvec3 h(got[0], got[1], got[2]);
            Verdict v;
            v.expected = exp;
            if (std::isfinite(glm::length(h)) && std::abs(glm::length(h) - 1) < 1e-4 &&
                std::abs(glm::dot(h, in.l)) < 1e-4) {
                v.pass = true;
            } else {
                // A property the output lacks is a diagnosis of its own: say which one, with its value.
                const double length = glm::length(h), along = glm::dot(h, in.l);
                v.diagnosed = true;
                v.hint = "any unit vector perpendicular to l is right here (the expected value is one of them); yours ";
                if (!std::isfinite(length))
                    v.hint += "is NaN: normalize(l + e) divides by zero when l = -e";
                else if (std::abs(length - 1) >= 1e-4)
                    v.hint += "has length " + formatScalar(length) + ", not 1";
                else
                    v.hint += "is not perpendicular to l (h·l = " + formatScalar(along) + ")";
            }
            return v;
        }
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], 1));
        return compareOutputs(
            exp, tol, got,
            [&] {
                std::vector<Misconception> m;
                auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
                add("h must be unit length: divide l + e by its length |l + e|", in.l + in.e);
                add("h must be unit length: (l + e) / 2 is not", (in.l + in.e) / 2.0);
                add("h bisects l and e: use l + e, not l - e", lightlab::normalizeOr(dvec3(in.l - in.e), dvec3(0)));
                if (in.opposite()) {
                    add("the limit for l = -e is perpendicular to l (toward n), not n itself", in.n);
                    add("for l = -e return the limit (n − (n·l) l) / |n − (n·l) l|, not a zero vector", dvec3(0));
                    add("your limit points away from n: use n − (n·l) l, not its negative", -expected);
                }
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "l = " + formatVec(in.l) + ", e = " + formatVec(in.e) + ", n = " + formatVec(in.n) +
               "  (|l + e| = " + formatScalar(glm::length(in.l + in.e)) + ")";
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeHalfVectorChecks() { return std::make_unique<HalfVectorChecks>(); }

}  // namespace lightlab::grading
