#pragma once
/// \file light.hpp
/// A light of the scene: one of the lecture's five types, with a name. Each type lives in
/// lights/<type>.hpp and .cpp: its parameters, incidence (E9), scene fields, description and power;
/// the table of types is lights/light_types.cpp (docs/design.md#adding-a-light-type).
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "lightlab/lights/area_light.hpp"
#include "lightlab/lights/directional_light.hpp"
#include "lightlab/lights/goniometric_light.hpp"
#include "lightlab/lights/point_light.hpp"
#include "lightlab/lights/spot_light.hpp"
#include "lightlab/spectral/scene_spectrum.hpp"

namespace lightlab {

/// The light itself: which type it is, with that type's parameters.
using LightSource = std::variant<PointLight, DirectionalLight, SpotLight, GoniometricLight, AreaLight>;

struct Light {
    std::string name;
    LightSource source;   ///< the light itself: its type and parameters
    bool enabled = true;  ///< the lab can switch a light off without removing it
    /// I(λ) of a scene with spectra, scaled to the luminance of the intensity (E34); none: D65.
    SceneSpectrumPtr spectrum;
};

/// "point", "directional", "spot", "goniometric", "area" (the scene file's `type`).
std::string_view lightTypeName(const Light&);
/// One line for lists: "spot 'key' at (1, 2, 3), axis (0, -1, 0), Θ = 30°, n = 20".
std::string describe(const Light&);
/// Lights with no position (directional) are "at infinity": l is the same everywhere.
bool isAtInfinity(const Light&);
/// The light's position (for gizmos and dragging); the direction itself for a directional light.
Vec3 lightPositionOrDirection(const Light&);
void setLightPositionOrDirection(Light&, const Vec3&);
/// The light's colour: its intensity I (point, directional, spot, goniometric) or its radiance L (area).
Color lightColour(const Light&);
void setLightColour(Light&, const Color&);
/// The light's distance attenuation [kc, kl, kq] (E6); nullptr for a type without one.
const Attenuation* attenuationOf(const Light&);
/// The light's total emitted flux Φ = ∫ I(ω) dω over all directions (E23), per channel, in the units of
/// its intensity times steradians (lm for cd); the emission alone, without distance attenuation.
/// nullopt for a directional light: it delivers I everywhere, its power has no finite value.
std::optional<Color> emittedFlux(const Light&);

}  // namespace lightlab
