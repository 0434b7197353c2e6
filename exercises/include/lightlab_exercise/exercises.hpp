#pragma once
/// \file exercises.hpp
/// The fourteen exercises' functions (ex14 has two), in the lecture's order. Each is defined in its own file
/// (exercises/exNN_*.cpp), whose doc comment states the formula, the conventions and the edge cases.
/// The grader, the lab's student mode and `lightlab render --impl student` call exactly these.
#include <vector>

#include "lightlab_exercise/types.hpp"

namespace lightlab::exercise {

/// ex01: Lambert diffuse, r_d ∘ I · max(0, n·l).
Color lambertDiffuse(Vec3 n, Vec3 l, Color rd, Color I);
/// ex02: ambient + diffuse, r_d ∘ I_a + r_d ∘ I · max(0, n·l).
Color ambientPlusDiffuse(Vec3 n, Vec3 l, Color rd, Color Ia, Color I);
/// ex03: the reflection vector r = 2 (n·l) n − l.
Vec3 reflectionVector(Vec3 n, Vec3 l);
/// ex04: Phong specular, r_s ∘ I · [n·l > 0] · max(0, r·e)^p.
Color phongSpecular(Vec3 n, Vec3 l, Vec3 e, Color rs, Color I, float p);
/// ex05: the half vector h = (l + e) / |l + e|, with its limit when l = −e.
Vec3 halfVector(Vec3 l, Vec3 e, Vec3 n);
/// ex06: Blinn-Phong specular, r_s ∘ I · [n·l > 0] · max(0, n·h)^q.
Color blinnPhongSpecular(Vec3 n, Vec3 l, Vec3 e, Color rs, Color I, float q);
/// ex07: a point light's l, distance, attenuation and what it delivers at x.
PointLightIncident pointLightIncident(Vec3 lightPosition, Color I, Attenuation attenuation, Vec3 x);
/// ex08: the spot factor, 0 outside the cone, else max(0, cos α)^n.
float spotFactor(Vec3 axis, Vec3 l, float cutoffDeg, float exponent);
/// ex09: bilinear lookup in a goniometric table I(θ, φ).
float tableLookup(const IntensityTable& table, float thetaDeg, float phiDeg);
/// ex10: the full model summed over several lights.
Color shadeAllLights(Vec3 n, Vec3 e, const Material& material, Model model, Color Ia,
                     const std::vector<LightAtPoint>& lights);
/// ex11: the hue-preserving display step.
Color displayPreserveHue(Color c);
/// ex12: the Blinn-Phong exponent q whose highlight matches a Phong highlight of exponent p.
float blinnPhongExponentMatchingPhong(float p);
/// ex13: a stratified k × k estimate of an area light's diffuse term (jitter: 2 k² numbers in [0, 1)).
Color areaLightDiffuse(const RectangleLight& light, int k, const std::vector<float>& jitter, Vec3 x, Vec3 n, Color rd);
/// ex14: a reflectance under a sampled light to XYZ, the perfect white at Y = 100 (band width Δλ in nm).
SurfaceXyz spectrumToXyz(const std::vector<float>& light, const std::vector<float>& reflectance,
                         const ColourMatching& cmf, float bandNm);
/// ex14: XYZ (white Y = 100) to linear sRGB (IEC 61966-2-1 primaries, D65 white), no transfer curve.
Color xyzToLinearSrgb(Vec3 xyz);

}  // namespace lightlab::exercise
