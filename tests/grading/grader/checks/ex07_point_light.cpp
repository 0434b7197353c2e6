// ex07 Point light: l, distance, attenuation 1 / (kc + kl d + kq d²) and f = I · attenuation.
// Reference: core's incidentAt(PointLight, x) (lights/point_light.hpp).
#include <cmath>
#include <limits>

#include "all_checks.hpp"
#include "lightlab/lights/point_light.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 position, I, attenuation, x;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        position = u.vec3();
        I = u.vec3();
        attenuation = u.vec3();
        x = u.vec3();
    }
};

/// l (3), distance, attenuation, delivered (3): the order of the exercise program's outputs.
std::vector<double> outputs(const dvec3& l, double distance, double attenuation, const dvec3& delivered) {
    std::vector<double> v;
    push(v, l);
    push(v, distance);
    push(v, attenuation);
    push(v, delivered);
    return v;
}

class PointLightChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex07"; }
    std::string generalHint() const override {
        return "d = length(position - x), l = (position - x) / d, attenuation = 1 / (kc + kl d + kq d²), delivered = I "
               "* attenuation";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 I(1, 0.8, 0.6), none(1, 0, 0);
        return {
            cases::pointLight("light 2 units straight above, no falloff", {0, 0, 2}, I, none, {0, 0, 0},
                              "with attenuation [1, 0, 0] the light delivers I at any distance"),
            cases::pointLight("inverse square law [0, 0, 1] at d = 2", {0, 0, 2}, I, {0, 0, 1}, {0, 0, 0},
                              "attenuation = 1 / (kc + kl d + kq d²) = 1 / 4 here"),
            cases::pointLight("[1, 0.5, 0.25] at d = 3", {1, 2, 3}, I, {1, 0.5, 0.25}, {1, -1, 3},
                              "attenuation = 1 / (kc + kl d + kq d²) = 1 / 4.75 here"),
            cases::pointLight("light below and to the side of the point", {2, -3, 1}, I, {1, 0.1, 0}, {-1, 1, 1},
                              "l points from x TOWARD the light: (position − x) / d"),
            cases::pointLight("linear falloff [0, 1, 0] close to the light (d = 0.5)", {0.5, 0, 0}, I, {0, 1, 0},
                              {0, 0, 0}, "attenuation may exceed 1: here 1 / (1 · 0.5) = 2"),
            cases::pointLight("far away, [0.5, 0, 0.01] at d = 100", {0, 100, 0}, {50, 50, 50}, {0.5, 0, 0.01},
                              {0, 0, 0}),
            cases::pointLight(
                "the light sits exactly on the point", {1, 1, 1}, I, none, {1, 1, 1},
                "a light exactly at x has no direction: return distance 0 and delivered black, never NaN"),
            // The gate d = 0 from above: a light 1/1024 away is not on the point.
            cases::pointLight("the light 1/1024 from the point (not on it)", {0.0009765625, 0, 0}, I, none, {0, 0, 0},
                              "only a light exactly at x is skipped: at d = 1/1024 l and d are defined"),
            cases::pointLight("constant and quadratic only [2, 0, 0.5] at d = 2", {0, -2, 0}, I, {2, 0, 0.5}, {0, 0, 0},
                              "attenuation = 1 / (kc + kl d + kq d²) = 1 / 4 here: kc counts"),
        };
    }

    Case randomCase(Random& random) const override {
        for (;;) {
            const dvec3 position = random.point(5), x = random.point(5);
            // A light very close to the point makes l ill-conditioned in float (position − x cancels).
            if (glm::length(position - x) < 0.5) continue;
            const dvec3 attenuation = random.chance(0.2)
                                          ? dvec3(1, 0, 0)
                                          : dvec3(random.uniform(0.1, 2), random.uniform(0, 1), random.uniform(0, 1));
            return cases::pointLight("random", position, random.color(0, 10), attenuation, x);
        }
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        lightlab::PointLight light;
        light.position = in.position;
        light.intensity = {in.I.x, in.I.y, in.I.z};
        light.attenuation = {in.attenuation.x, in.attenuation.y, in.attenuation.z};
        const lightlab::IncidentT<double> ref = lightlab::incidentAt<double>(light, in.x);
        const dvec3 delivered(ref.delivered.r, ref.delivered.g, ref.delivered.b);
        const std::vector<double> exp = outputs(ref.l, ref.distance, ref.attenuation, delivered);
        const bool atPoint = ref.skipped == lightlab::SkipReason::LightAtSurfacePoint;
        // Float error of position − x is ~1e-7 of the coordinates; l's relative error grows as 1/d.
        const double extent = std::max(glm::length(in.position), glm::length(in.x)) + 1;
        const double lScale = atPoint ? 0 : extent / ref.distance;
        const double unchecked = std::numeric_limits<double>::infinity();
        std::vector<double> tol;
        for (int i = 0; i < 3; ++i) tol.push_back(atPoint ? unchecked : floatTolerance(ref.l[i], lScale));
        tol.push_back(floatTolerance(ref.distance, extent));
        tol.push_back(atPoint ? unchecked : floatTolerance(ref.attenuation, ref.attenuation * lScale));
        for (int i = 0; i < 3; ++i)
            tol.push_back(floatTolerance(delivered[i], in.I[i] * ref.attenuation * (1 + lScale)));
        return compareOutputs(
            exp, tol, got,
            [&] {
                std::vector<Misconception> m;
                if (atPoint) return m;
                const dvec3 toLight = in.position - in.x;
                const double d = glm::length(toLight), kc = in.attenuation.x, kl = in.attenuation.y,
                             kq = in.attenuation.z;
                const double att = ref.attenuation;
                m.push_back({"your l points away from the light: l = (light position − x) / d points from x TOWARD it",
                             outputs(-ref.l, d, att, delivered)});
                m.push_back({"l must be unit length: divide position − x by the distance d",
                             outputs(toLight, d, att, delivered)});
                m.push_back({"the attenuation is the reciprocal 1 / (kc + kl d + kq d²)",
                             outputs(ref.l, d, kc + kl * d + kq * d * d, in.I * (kc + kl * d + kq * d * d))});
                m.push_back({"the quadratic term is kq · d², squared: 1 / (kc + kl d + kq d²)",
                             outputs(ref.l, d, 1 / (kc + kl * d + kq * d), in.I / (kc + kl * d + kq * d))});
                m.push_back({"use the file's coefficients: 1 / (kc + kl d + kq d²), not always 1 / d²",
                             outputs(ref.l, d, 1 / (d * d), in.I / (d * d))});
                m.push_back({"you left out kc and kl: the attenuation is 1 / (kc + kl d + kq d²), not 1 / (kq d²)",
                             outputs(ref.l, d, 1 / (kq * d * d), in.I / (kq * d * d))});
                m.push_back(
                    {"delivered is I times the attenuation: f = I · attenuation", outputs(ref.l, d, att, in.I)});
                m.push_back({"you applied the attenuation twice: delivered = I · attenuation",
                             outputs(ref.l, d, att, in.I * att * att)});
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        return "light position = " + formatVec(in.position) + ", I = " + formatVec(in.I) +
               ", attenuation [kc, kl, kq] = " + formatVec(in.attenuation) + ", x = " + formatVec(in.x) +
               "  (d = " + formatScalar(glm::length(in.position - in.x)) + ")";
    }

    std::string describeOutput(const std::vector<double>& v) const override {
        if (v.size() != 8) return formatValues(v);
        return "l = " + formatVec({v[0], v[1], v[2]}) + ", distance = " + formatScalar(v[3]) +
               ", attenuation = " + formatScalar(v[4]) + ", delivered = " + formatVec({v[5], v[6], v[7]});
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makePointLightChecks() { return std::make_unique<PointLightChecks>(); }

}  // namespace lightlab::grading
