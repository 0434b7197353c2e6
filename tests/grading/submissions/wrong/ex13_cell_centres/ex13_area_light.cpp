// wrong/ex13_cell_centres: samples at the strata centres, ignoring the jitter
// (derived from solutions/ex13_area_light.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 13: Area light: stratified diffuse (lecture: "Area light source").
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// A stratified estimate of an area light's diffuse term (lecture: "Area light source"; superposition,
/// "I(λ) = Σ_j I_j(λ)": the rectangle acts as k × k small point emitters, one per stratum):
///
///     A = |edgeU × edgeV|,  N_L = (edgeU × edgeV) / A        the light's area and front normal
///     for i in 0 .. k−1, and inside it for j in 0 .. k−1 (stratum (i, j) of a k × k grid):
///         u = (i + jitter[2 (i k + j)]) / k,   v = (j + jitter[2 (i k + j) + 1]) / k
///         y = center + (u − 1/2) · edgeU + (v − 1/2) · edgeV  the sample point in stratum (i, j)
///         d = |y − x|,  l = (y − x) / d
///         cos θ' = N_L · (−l)      (|N_L · (−l)| when twoSided)    the emitter's cosine toward x
///         if cos θ' ≤ 0 the sample faces away: it adds nothing
///         f = L · cos θ' · (A / k²) / d²                      what this small emitter delivers at x
///         diffuse += r_d ∘ f · max(0, n·l)
///
/// x  the surface point; n its unit normal; rd the diffuse colour; k ≥ 1.
/// jitter holds 2 k² numbers in [0, 1): where each sample lies inside its stratum (0.5, 0.5 is the
/// stratum's centre). The caller chooses them: the lab passes the pattern core uses, so your image can
/// match the reference's exactly.
/// Edge cases: a light behind the surface, or facing away from x, gives black; k = 1 is a single
/// sample; each sample stands for the area A/k², so more samples must not make the light brighter.
Color areaLightDiffuse(const RectangleLight& light, int k, const std::vector<float>& jitter, Vec3 x, Vec3 n, Color rd) {
    const Vec3 frontTimesArea = glm::cross(light.edgeU, light.edgeV);
    const float area = glm::length(frontTimesArea);
    if (k < 1 || area == 0.0f) return Color(0.0f);
    const Vec3 lightNormal = frontTimesArea / area;
    const float sampleArea = area / float(k * k);
    Color diffuse(0.0f);
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
            const std::size_t s = 2 * std::size_t(i * k + j);
            const float u = (float(i) + 0.5f) / float(k), v = (float(j) + 0.5f) / float(k);
            (void)s;
            const Vec3 y = light.center + (u - 0.5f) * light.edgeU + (v - 0.5f) * light.edgeV;
            const Vec3 toLight = y - x;
            const float d = glm::length(toLight);
            if (d == 0.0f) continue;
            const Vec3 l = toLight / d;
            float cosEmitter = glm::dot(lightNormal, -l);
            if (light.twoSided) cosEmitter = std::abs(cosEmitter);
            if (cosEmitter <= 0.0f) continue;  // this part of the light faces away from x
            const Color f = light.radiance * (cosEmitter * sampleArea / (d * d));
            diffuse += rd * f * std::max(0.0f, glm::dot(n, l));
        }
    }
    return diffuse;
}

}  // namespace lightlab::exercise
