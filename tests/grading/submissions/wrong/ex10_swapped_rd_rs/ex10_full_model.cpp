// wrong/ex10_swapped_rd_rs: the diffuse and specular colours swapped
// (derived from solutions/ex10_full_model.cpp; graded by ctest, see tests/grading/submissions/expectations.json)
// Exercise 10: Full model over several lights (docs/equations.md#e16).
// Reference solution: the same file as exercises/ with the function answered.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {

/// h = (l + e) / |l + e| with its limit for l = −e (ex05).
Vec3 halfVector(Vec3 l, Vec3 e, Vec3 n) {
    const Vec3 sum = l + e;
    const float length = glm::length(sum);
    if (length > 1e-6f) return sum / length;
    const Vec3 towardN = n - glm::dot(n, l) * l;
    const float towardNLength = glm::length(towardN);
    if (towardNLength > 1e-6f) return towardN / towardNLength;
    const Vec3 helper = std::abs(l.x) < 0.9f ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(l, helper));
}

/// S_j for a light in front of the surface: max(0, r·e)^p (Phong) or max(0, n·h)^p (Blinn-Phong).
float specularFactor(Model model, Vec3 n, Vec3 l, Vec3 e, float p) {
    if (model == Model::Phong) {
        const Vec3 r = 2.0f * glm::dot(n, l) * n - l;
        return std::pow(std::max(0.0f, glm::dot(r, e)), p);
    }
    const Vec3 h = halfVector(l, e, n);
    return std::pow(std::max(0.0f, glm::dot(n, h)), p);
}

}  // namespace

/// The full local lighting model summed over several lights (E16, summed as in E1):
///
///     I   = r_d ∘ I_a + Σ_j  f_j ∘ ( r_d max(0, n·l_j) + r_s S_j )
///     S_j = 0                        if n·l_j ≤ 0  (no specular from a light behind the surface)
///         = max(0, r_j·e)^p          Phong         (r_j = 2 (n·l_j) n − l_j)
///         = max(0, n·h_j)^p          Blinn-Phong   (h_j = (l_j + e) / |l_j + e|)
///     S_j = 0 for the Lambert model (ambient + diffuse only)
///
/// n, e        unit normal, unit direction toward the eye
/// material    r_d (diffuse), r_s (specular), p (shininess: the exponent of either model)
/// lights[j]   l_j (unit, toward light j) and f_j = what light j delivers at the point
/// Ia          the ambient light I_a
///
/// Edge cases: no lights gives r_d ∘ I_a; the ambient term is added once, not once per light;
/// lights behind the surface add nothing; l_j = −e takes h_j from ex05's limit (tested here too).
/// Copy what you need from ex03-ex06 into the unnamed namespace below.
Color shadeAllLights(Vec3 n, Vec3 e, const Material& material, Model model, Color Ia,
                     const std::vector<LightAtPoint>& lights) {
    const Color rd = material.specular;  // swapped with rs
    Color total = rd * Ia;  // ambient, once
    for (const LightAtPoint& light : lights) {
        const float nDotL = glm::dot(n, light.l);
        if (nDotL <= 0.0f) continue;  // behind the surface: no diffuse, no specular
        Color reflected = rd * nDotL;
        if (model != Model::Lambert)
            reflected += material.diffuse * specularFactor(model, n, light.l, e, material.shininess);
        total += light.delivered * reflected;
    }
    return total;
}

}  // namespace lightlab::exercise
