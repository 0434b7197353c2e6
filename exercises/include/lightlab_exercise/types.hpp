#pragma once
/// \file types.hpp
/// The few types the exercises share. This header and GLM are all an exercise may include:
/// core's implementation is what your functions are compared with, so it is not visible here.
///
/// Conventions (the same as core's, see docs/exercises.md):
/// - Colours are linear RGB, one float per channel (c.r, c.g, c.b). They may exceed 1 until the
///   display step (ex11) and are multiplied per channel: rd * I is the lecture's r_d ∘ I.
/// - Every direction points AWAY from the surface point x: n (normal), l (toward the light),
///   e (toward the eye), r (l mirrored about n), h (half vector). Inputs are unit length.
/// - The model uses max(0, ·) on every dot product, and pow(0, 0) = 1.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab::exercise {

using Vec3 = glm::vec3;   ///< a direction or a position (x, y, z)
using Color = glm::vec3;  ///< linear RGB (r, g, b): glm::vec3 names its channels r, g, b too

/// Thrown by every stub: the grader reports "not implemented yet", the lab falls back to core.
class NotImplemented : public std::logic_error {
public:
    NotImplemented(const std::string& exercise, const std::string& hint)
        : std::logic_error(exercise + " is not implemented yet: " + hint), exercise_(exercise) {}
    const std::string& exercise() const { return exercise_; }

private:
    std::string exercise_;
};

/// Distance attenuation [kc, kl, kq] of a point or spot light: factor 1 / (kc + kl·d + kq·d²).
struct Attenuation {
    float constant = 1;   ///< kc
    float linear = 0;     ///< kl
    float quadratic = 0;  ///< kq
};

/// What a point light delivers at a surface point x (ex07).
struct PointLightIncident {
    Vec3 l{0, 0, 1};        ///< unit, from x toward the light
    float distance = 0;     ///< |light position − x|
    float attenuation = 1;  ///< 1 / (kc + kl·d + kq·d²)
    Color delivered{0.0f};  ///< f = I · attenuation: what arrives at x
};

/// A goniometric table I(θ, φ) of relative intensities (ex09). Angles in degrees.
/// θ: polar angle from the lamp's axis, strictly ascending, at least two entries, within [0, 180].
/// φ: azimuth around the axis; either ONE entry (the lamp is rotationally symmetric) or strictly
///    ascending from 0 to 360 inclusive (the column at 360 repeats the one at 0).
struct IntensityTable {
    std::vector<float> thetaDeg;
    std::vector<float> phiDeg;
    std::vector<float> values;  ///< values[iPhi * thetaDeg.size() + iTheta] ≥ 0
    float at(std::size_t iPhi, std::size_t iTheta) const { return values[iPhi * thetaDeg.size() + iTheta]; }
};

/// Surface reflectance of the lecture's model: I = r_d I_a + Σ (r_d cos φ + r_s cos^p Θ) I_j.
struct Material {
    Color diffuse{0.8f};   ///< r_d, the diffuse colour (it also reflects the ambient light)
    Color specular{0.0f};  ///< r_s, the specular colour
    float shininess = 32;  ///< p (Phong) or q (Blinn-Phong), ≥ 0
};

/// Which specular term the model uses (ex10).
enum class Model { Lambert, Phong, BlinnPhong };

/// One light as seen from the surface point, already evaluated (ex10): its direction and f_j.
struct LightAtPoint {
    Vec3 l{0, 0, 1};        ///< unit, toward the light
    Color delivered{0.0f};  ///< f_j = I_j · attenuation_j · spot_j
};

/// A rectangular area light of uniform radiance L (ex13). The rectangle is
/// { center + s·edgeU + t·edgeV : s, t in [−1/2, 1/2] }; its front faces cross(edgeU, edgeV).
struct RectangleLight {
    Vec3 center{0, 0, 0};
    Vec3 edgeU{1, 0, 0};    ///< one full edge
    Vec3 edgeV{0, 1, 0};    ///< the other full edge
    Color radiance{1.0f};   ///< L, linear RGB
    bool twoSided = false;  ///< true: both faces emit (use |cos θ'|)
};

/// The CIE colour-matching functions x̄, ȳ, z̄ (ex14), sampled at the same wavelengths as the spectra
/// they are summed with: xBar[i], yBar[i], zBar[i] at λ_i.
struct ColourMatching {
    std::vector<float> xBar, yBar, zBar;
};

/// A surface's colour under a light (ex14): the light's ∫ ȳ S dλ and the surface's XYZ on the scale
/// where the perfect white (reflectance 1) under that light has Y = 100.
struct SurfaceXyz {
    float lightY = 0;  ///< Σ_i S(λ_i) ȳ(λ_i) Δλ: the integral ∫ ȳ S dλ that normalises
    Vec3 xyz{0.0f};    ///< (X, Y, Z) = 100 / ∫ ȳ S dλ · Σ_i r(λ_i) S(λ_i) (x̄, ȳ, z̄)(λ_i) Δλ
};

}  // namespace lightlab::exercise
