#pragma once
/// \file light.hpp
/// A light of the scene: one of the lecture's five kinds, with a name.
#include <string>
#include <string_view>
#include <variant>

#include "lightlab/lights/area_light.hpp"
#include "lightlab/lights/directional_light.hpp"
#include "lightlab/lights/goniometric_light.hpp"
#include "lightlab/lights/point_light.hpp"
#include "lightlab/lights/spot_light.hpp"

namespace lightlab {

using LightKind = std::variant<PointLight, DirectionalLight, SpotLight, GoniometricLight, AreaLight>;

struct Light {
    std::string name;
    LightKind kind;
    bool enabled = true;  ///< the lab can switch a light off without removing it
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

}  // namespace lightlab
