#include "specular_common.hpp"

#include <cmath>

#include "lightlab/lighting_terms.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 n, l, e, rs, I;
    double p;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        n = u.vec3();
        l = u.vec3();
        e = u.vec3();
        rs = u.vec3();
        I = u.vec3();
        p = u.scalar();
    }
};

/// The base of the power: r·e (Phong) or n·h (Blinn-Phong), raw.
double base(const Input& in, SpecularModel model) {
    if (model == SpecularModel::Phong) return glm::dot(lightlab::reflectAboutNormal(in.n, in.l), in.e);
    return glm::dot(in.n, lightlab::halfVector(in.l, in.e, in.n));
}

/// Core's factor, the one the explained path renders with: E13 (Phong) or E15 (Blinn-Phong).
double referenceFactor(const Input& in, SpecularModel model) {
    const double nDotL = glm::dot(in.n, in.l);
    if (model == SpecularModel::Phong)
        return lightlab::phongSpecularFactor(nDotL, lightlab::reflectAboutNormal(in.n, in.l), in.e, in.p);
    return lightlab::blinnPhongSpecularFactor(nDotL, in.n, lightlab::halfVector(in.l, in.e, in.n), in.p);
}

double clampedPow(double b, double p) { return p == 0 ? 1.0 : (b <= 0 ? 0.0 : std::pow(b, p)); }

}  // namespace

Case randomSpecularCase(Random& random, SpecularModel model) {
    for (;;) {
        const dvec3 n = random.unitVector();
        // Half of the lights in front, the eye mostly in front: the interesting region of the model.
        const dvec3 l = random.chance(0.75) ? random.inHemisphere(n) : random.unitVector();
        const dvec3 e = random.chance(0.8) ? random.inHemisphere(n) : random.unitVector();
        if (std::abs(glm::dot(n, l)) < 1e-3 || glm::length(l + e) < 0.05) continue;
        const double p =
            random.chance(0.5)
                ? double(std::vector<int>{0, 1, 2, 3, 5, 8, 16, 32, 64, 128}[std::size_t(random.integer(0, 9))])
                : random.uniform(0.5, 200);
        return model == SpecularModel::Phong
                   ? cases::phong("random", n, l, e, random.color(0, 1), random.color(0, 3), p)
                   : cases::blinnPhong("random", n, l, e, random.color(0, 1), random.color(0, 3), p);
    }
}

Verdict judgeSpecular(const Case& c, const std::vector<double>& got, SpecularModel model,
                      const std::string& fallbackHint) {
    const Input in(c);
    const double factor = referenceFactor(in, model);
    const dvec3 expected = in.rs * in.I * factor;
    // The base's float error: r or h (a few ulp) dotted with e; 1e-5 is 50 times more than that.
    const double b = base(in, model);
    const bool front = glm::dot(in.n, in.l) > 0;
    const double powerTol = front ? powerTolerance(b, in.p, 1e-5) : 0.0;
    std::vector<double> exp, tol;
    push(exp, expected);
    for (int i = 0; i < 3; ++i) {
        const double scale = in.rs[i] * in.I[i];
        tol.push_back(floatTolerance(expected[i], scale) + scale * powerTol);
    }
    return compareOutputs(
        exp, tol, got,
        [&] {
            const double nDotL = glm::dot(in.n, in.l);
            const dvec3 r = lightlab::reflectAboutNormal(in.n, in.l), h = lightlab::halfVector(in.l, in.e, in.n);
            const double rDotE = glm::dot(r, in.e), nDotH = glm::dot(in.n, h);
            const double own = model == SpecularModel::Phong ? rDotE : nDotH;
            const dvec3 rsI = in.rs * in.I;
            std::vector<Misconception> m;
            auto add = [&](std::string hint, dvec3 v) { m.push_back({std::move(hint), {v.x, v.y, v.z}}); };
            const std::string dot = model == SpecularModel::Phong ? "r·e" : "n·h";
            // At n·l = 0 exactly a gate n·l >= 0 and a missing gate give the same value: say both.
            if (nDotL == 0)
                add("a grazing light (n·l = 0) gives no specular: the gate [n·l > 0] is strict (yours lets n·l = 0 "
                    "through: n·l >= 0, or no gate at all)",
                    rsI * clampedPow(own, in.p));
            add("specular from a light behind the surface: return black when n·l <= 0", rsI * clampedPow(own, in.p));
            if (nDotL > 0) {
                // Detectable only where the exponent has a fraction (edge cases and half the random ones).
                if (in.p != std::trunc(in.p))
                    add("the exponent is a float: you cut it to an integer (" + formatScalar(in.p) + " became " +
                            formatScalar(std::trunc(in.p)) + "); pass it to pow as it is",
                        rsI * clampedPow(own, std::trunc(in.p)));
                add("you did not clamp " + dot + ": use max(0, " + dot + ") before the power",
                    rsI * std::pow(own, in.p));
                add("with p = 0 the factor is 1 for every light in front (pow(0, 0) = 1): do not return 0 when " + dot +
                        " <= 0 before applying the power",
                    in.p == 0 && own <= 0 ? dvec3(0) : rsI * clampedPow(own, in.p));
                add("you left out rs, the specular colour: specular = rs * I * factor", in.I * clampedPow(own, in.p));
                add("you left out I, what the light delivers: specular = rs * I * factor",
                    in.rs * clampedPow(own, in.p));
                add("p is an exponent: pow(max(0, " + dot + "), p), not a factor", rsI * std::max(0.0, own) * in.p);
                if (model == SpecularModel::Phong) {
                    add("that is Blinn-Phong's (n·h)^p: Phong uses r, the reflection of l about n, and (r·e)^p",
                        rsI * clampedPow(nDotH, in.p));
                    add("your r points the wrong way (glm::reflect(l, n) gives -r: it expects the incoming direction, "
                        "use "
                        "glm::reflect(-l, n) or 2 (n·l) n − l)",
                        rsI * clampedPow(-rDotE, in.p));
                    add("the sign of l in r is wrong: r = 2 (n·l) n − l, not 2 (n·l) n + l",
                        rsI * clampedPow(glm::dot(2.0 * nDotL * in.n + in.l, in.e), in.p));
                } else {
                    add("that is Phong's (r·e)^q: Blinn-Phong uses the half vector h = (l + e) / |l + e| and (n·h)^q",
                        rsI * clampedPow(rDotE, in.p));
                    add("h must be unit length: normalize l + e before the dot product",
                        rsI * clampedPow(glm::dot(in.n, in.l + in.e), in.p));
                }
            }
            return m;
        },
        fallbackHint);
}

std::string describeSpecularInput(const Case& c, SpecularModel model) {
    const Input in(c);
    std::string s = "n = " + formatVec(in.n) + ", l = " + formatVec(in.l) + ", e = " + formatVec(in.e) +
                    ", rs = " + formatVec(in.rs) + ", I = " + formatVec(in.I) +
                    (model == SpecularModel::Phong ? ", p = " : ", q = ") + formatScalar(in.p);
    s += "  (n·l = " + formatScalar(glm::dot(in.n, in.l)) + ", " +
         (model == SpecularModel::Phong ? "r·e = " : "n·h = ") + formatScalar(base(in, model)) + ")";
    return s;
}

}  // namespace lightlab::grading
