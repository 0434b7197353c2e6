// ex13 Area light, stratified k × k estimate of the diffuse term with given jitter.
// Reference: core's explained path (shadeExplainedWithEye, Lambert) on the superposition the lecture
// describes: one small emitter per sample, each a core SpotLight at the sample point with axis N_L,
// cutoff 90°, exponent 1 (I(θ') = I0 cos θ'), intensity L · A/k² and the inverse-square law
// [0, 0, 1]; a two-sided light adds a second spot facing −N_L. Its diffuse sum is Σ r_d f max(0, n·l).
#include <cmath>

#include "all_checks.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab_grading/case_builders.hpp"

namespace lightlab::grading {

namespace {

struct Input {
    dvec3 center, edgeU, edgeV, radiance, x, n, rd;
    bool twoSided = false;
    int k = 1;
    std::vector<double> jitter;
    explicit Input(const Case& c) {
        Unpack u(c.in);
        center = u.vec3();
        edgeU = u.vec3();
        edgeV = u.vec3();
        radiance = u.vec3();
        twoSided = u.scalar() != 0;
        k = u.integer();
        for (int i = 0; i < 2 * k * k; ++i) jitter.push_back(u.scalar());
        x = u.vec3();
        n = u.vec3();
        rd = u.vec3();
    }
    dvec3 samplePoint(int i, int j, bool centres) const {
        const std::size_t s = 2 * std::size_t(i * k + j);
        const double u = (i + (centres ? 0.5 : jitter[s])) / k, v = (j + (centres ? 0.5 : jitter[s + 1])) / k;
        return center + (u - 0.5) * edgeU + (v - 0.5) * edgeV;
    }
};

lightlab::Color color(const dvec3& v) { return {v.x, v.y, v.z}; }

dvec3 reference(const Input& in) {
    const dvec3 cross = glm::cross(in.edgeU, in.edgeV);
    const double area = glm::length(cross);
    const dvec3 normal = cross / area;
    lightlab::Scene scene;
    scene.model = lightlab::LightingModel::Lambert;
    for (int i = 0; i < in.k; ++i)
        for (int j = 0; j < in.k; ++j)
            for (int side = 0; side < (in.twoSided ? 2 : 1); ++side) {
                lightlab::SpotLight emitter;
                emitter.position = in.samplePoint(i, j, false);
                emitter.axis = side == 0 ? normal : -normal;
                emitter.cutoffDeg = 90;
                emitter.exponent = 1;
                emitter.intensity = color(in.radiance * (area / (in.k * in.k)));
                emitter.attenuation = {0, 0, 1};
                scene.lights.push_back({"sample", emitter, true, {}});
            }
    lightlab::SurfacePointT<double> point;
    point.x = in.x;
    point.n = in.n;
    point.material.diffuse = color(in.rd);
    const lightlab::Color d = lightlab::shadeExplainedWithEye(scene, point, in.n).diffuseSum;
    return {d.r, d.g, d.b};
}

/// The estimate with some of its rules changed, for the misconceptions.
struct Variant {
    bool noEmitterCosine = false, noInverseSquare = false, fullAreaPerSample = false, cellCentres = false;
    bool unclampedNDotL = false, ignoreTwoSided = false, diagonalOnly = false;
};

dvec3 estimate(const Input& in, const Variant& v) {
    const dvec3 cross = glm::cross(in.edgeU, in.edgeV);
    const double area = glm::length(cross);
    const dvec3 lightNormal = cross / area;
    const double sampleArea = v.fullAreaPerSample ? area : area / (in.k * in.k);
    dvec3 sum(0);
    for (int i = 0; i < in.k; ++i) {
        for (int j = 0; j < in.k; ++j) {
            if (v.diagonalOnly && i != j) continue;
            const dvec3 toLight = in.samplePoint(i, j, v.cellCentres) - in.x;
            const double d = glm::length(toLight);
            const dvec3 l = toLight / d;
            double cosEmitter = glm::dot(lightNormal, -l);
            if (in.twoSided && !v.ignoreTwoSided) cosEmitter = std::abs(cosEmitter);
            if (cosEmitter <= 0) continue;
            const double nDotL = glm::dot(in.n, l);
            const double arriving =
                (v.noEmitterCosine ? 1.0 : cosEmitter) * sampleArea / (v.noInverseSquare ? 1.0 : d * d);
            sum += in.rd * in.radiance * arriving * (v.unclampedNDotL ? nDotL : std::max(0.0, nDotL));
        }
    }
    return sum;
}

std::vector<double> randomJitter(Random& random, int k) {
    std::vector<double> j(2 * std::size_t(k) * std::size_t(k));
    for (double& v : j) v = random.uniform();
    return j;
}

class AreaLightChecks final : public ExerciseChecks {
public:
    std::string id() const override { return "ex13"; }
    std::string generalHint() const override {
        return "sum over the k × k strata: y = center + (u − 1/2) edgeU + (v − 1/2) edgeV with u = (i + "
               "jitter[2(ik+j)]) / k, "
               "v = (j + jitter[2(ik+j)+1]) / k; f = L cos θ' (A/k²) / d², add rd * f * max(0, n·l); skip samples with "
               "cos θ' <= 0";
    }

    std::vector<Case> edgeCases() const override {
        const dvec3 up(0, 0, 1), rd(0.8, 0.6, 0.4), L(4, 4, 3.5);
        // A square 2 above the origin whose front (edgeU × edgeV) faces down, toward the point.
        const dvec3 c(0, 0, 2), u(0.4, 0, 0), v(0, -0.4, 0);
        Random random(13);
        return {
            cases::areaLight("small square straight above, k = 1, sample at the centre", c, u, v, L, false, 1, {},
                             {0, 0, 0}, up, rd, "one sample: f = L cos θ' A / d²"),
            cases::areaLight("the same light, k = 4, jittered: not brighter", c, u, v, L, false, 4,
                             randomJitter(random, 4), {0, 0, 0}, up, rd,
                             "each of the k² samples stands for the area A/k²"),
            cases::areaLight("jitter at the strata's corners (all 0)", c, u, v, L, false, 2,
                             std::vector<double>(8, 0.0), {0.3, 0.2, 0}, up, rd,
                             "the jitter says where in its stratum each sample lies: u = (i + jitter[2(ik+j)]) / k"),
            cases::areaLight("facing away (one-sided)", c, u, -v, L, false, 3, randomJitter(random, 3), {0, 0, 0}, up,
                             rd, "the light's front faces cross(edgeU, edgeV): seen from behind it gives nothing"),
            cases::areaLight("facing away but two-sided", c, u, -v, L, true, 3, randomJitter(random, 3), {0, 0, 0}, up,
                             rd, "a two-sided light emits from both faces: use |cos θ'|"),
            cases::areaLight("light behind the surface", c, u, v, L, false, 3, randomJitter(random, 3), {0, 0, 0}, -up,
                             rd, "the light is behind the surface: black"),
            cases::areaLight("large light close to the surface, k = 8", {0.3, 0, 0.6}, {2, 0, 0}, {0, -1.5, 0},
                             {1, 1, 1}, false, 8, randomJitter(random, 8), {0, 0, 0}, up, rd,
                             "close to a large light cos θ', n·l and d vary over the light"),
            cases::areaLight("tilted light beside the point, k = 5", {1.5, 0.5, 1}, {0, 0.8, 0}, {0.3, 0, -0.9},
                             {2, 1, 0.5}, false, 5, randomJitter(random, 5), {0, 0, 0},
                             glm::normalize(dvec3(0.3, 0, 1)), {0.5, 0.9, 0.3}),
            cases::areaLight("partly behind the surface, k = 6", {0, 0, 0.3}, {3, 0, 0}, {0, 0, -2}, {1, 1, 1}, true, 6,
                             randomJitter(random, 6), {0, -1, 0}, glm::normalize(dvec3(1, 0.2, 0.1)), rd,
                             "samples with n·l <= 0 add nothing: max(0, n·l) per sample"),
            // The gates' boundaries: the point in the light's own plane (cos θ' = 0 exactly for every
            // sample, the surface facing the light) and the jitter at the far corners of the strata.
            cases::areaLight("the point in the light's plane (cos θ' = 0)", c, u, v, L, false, 3,
                             randomJitter(random, 3), {2, 0, 2}, {-1, 0, 0}, rd,
                             "seen edge-on (cos θ' = 0) the light sends nothing toward the point: black"),
            cases::areaLight("jitter at the strata's far corners (just below 1)", c, u, v, L, false, 2,
                             std::vector<double>(8, 0.99999994), {0.3, 0.2, 0}, up, rd,
                             "u = (i + jitter[2(ik+j)]) / k stays inside stratum i for jitter < 1"),
        };
    }

    Case randomCase(Random& random) const override {
        for (;;) {
            const dvec3 center = random.point(2);
            const dvec3 u = random.unitVector() * random.uniform(0.3, 2),
                        v = random.unitVector() * random.uniform(0.3, 2);
            if (glm::length(glm::cross(u, v)) < 0.1) continue;
            const dvec3 x = random.point(3);
            // Not too close to the light: 1/d² of a sample right next to x is ill-conditioned in float.
            if (glm::length(x - center) < (glm::length(u) + glm::length(v)) / 2 + 0.3) continue;
            const dvec3 n = random.chance(0.7) ? random.inHemisphere(glm::normalize(center - x)) : random.unitVector();
            const int k = random.integer(1, 8);
            return cases::areaLight("random", center, u, v, random.color(0, 3), random.chance(0.25), k,
                                    randomJitter(random, k), x, n, random.color(0, 1));
        }
    }

    Verdict judge(const Case& c, const std::vector<double>& got) const override {
        const Input in(c);
        const dvec3 expected = reference(in);
        const double area = glm::length(glm::cross(in.edgeU, in.edgeV));
        std::vector<double> exp, tol;
        push(exp, expected);
        for (int i = 0; i < 3; ++i) tol.push_back(floatTolerance(expected[i], in.rd[i] * in.radiance[i] * area * 1e-2));
        return compareOutputs(
            exp, tol, got,
            [&] {
                std::vector<Misconception> m;
                auto add = [&](std::string hint, const Variant& v) {
                    const dvec3 value = estimate(in, v);
                    m.push_back({std::move(hint), {value.x, value.y, value.z}});
                };
                Variant v;
                v.noEmitterCosine = true;
                add("each sample emits L cos θ' (A/k²): you left out the cosine at the light, N_L · (−l)", v);
                v = {};
                v.noInverseSquare = true;
                add("what a sample delivers falls off with the square of the distance: divide by d²", v);
                v = {};
                v.fullAreaPerSample = true;
                add("each of the k² samples stands for the area A/k², not the whole area A", v);
                v = {};
                v.diagonalOnly = true;
                add("a k × k grid has k² samples: loop over i and, inside, over j", v);
                v = {};
                v.cellCentres = true;
                add("place each sample at its jittered point, u = (i + jitter[2(ik+j)]) / k and v = (j + "
                    "jitter[2(ik+j)+1]) / k, "
                    "not at the centre of its stratum",
                    v);
                v = {};
                v.unclampedNDotL = true;
                add("samples behind the surface add nothing: use max(0, n·l) per sample", v);
                v = {};
                v.ignoreTwoSided = true;
                add("a two-sided light emits from both faces: take |cos θ'| when twoSided is set", v);
                return m;
            },
            c.hint.empty() ? generalHint() : c.hint);
    }

    std::string describeInput(const Case& c) const override {
        const Input in(c);
        std::string jitter;
        for (std::size_t i = 0; i < in.jitter.size() && i < 8; ++i)
            jitter += (i ? ", " : "") + formatScalar(in.jitter[i]);
        if (in.jitter.size() > 8) jitter += ", ... (" + std::to_string(in.jitter.size()) + " numbers)";
        return "light: center = " + formatVec(in.center) + ", edgeU = " + formatVec(in.edgeU) +
               ", edgeV = " + formatVec(in.edgeV) + ", L = " + formatVec(in.radiance) +
               (in.twoSided ? ", two-sided" : ", one-sided") + "; k = " + std::to_string(in.k) + ", jitter = [" +
               jitter + "], x = " + formatVec(in.x) + ", n = " + formatVec(in.n) + ", rd = " + formatVec(in.rd);
    }
};

}  // namespace

std::unique_ptr<ExerciseChecks> makeAreaLightChecks() { return std::make_unique<AreaLightChecks>(); }

}  // namespace lightlab::grading
