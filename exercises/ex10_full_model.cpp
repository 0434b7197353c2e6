// Exercise 10: Full model over several lights (docs/equations.md#e16).
// Replace the `throw` with your implementation; `tests/grade` checks it, the lab shows it.
#include <algorithm>
#include <cmath>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

namespace {
// Helpers of your own go here: inside this unnamed namespace they cannot clash with other files.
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
    throw NotImplemented("ex10", "start from rd * Ia, then add f_j * (rd * max(0, n·l_j) + rs * S_j) for every light");
}

}  // namespace lightlab::exercise
