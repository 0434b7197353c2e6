// Exercise 13: Area light: stratified diffuse (docs/equations.md#e21).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
}  // namespace

/// A stratified estimate of an area light's diffuse term (E21):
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
    throw NotImplemented(
        "ex13", "sum k*k point-like samples, each delivering L cos(theta) (A/k^2) / d^2, times rd max(0, n·l)");
}

}  // namespace lightlab::exercise
