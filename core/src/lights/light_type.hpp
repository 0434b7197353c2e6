#pragma once
// The registry of light types: one row per type of LightSource, each row's functions defined with the
// type's incidence in lights/<type>.cpp, the table itself in lights/light_types.cpp. Scene reading
// and writing, descriptions, positions and power go through it (docs/design.md#adding-a-light-type).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "lightlab/lights/light.hpp"
#include "scene/field_reader.hpp"

namespace lightlab::detail {

using OrderedJson = nlohmann::ordered_json;

struct LightType {
    std::string_view name;  ///< the scene file's `type`
    /// Reads the type's own fields (after type, name and enabled) in the order of its messages;
    /// `fields` gets their list for FieldReader::finish. `sceneFile` locates files the light names.
    LightSource (*parse)(FieldReader&, const std::string& sceneFile, std::string& fields);
    /// Writes the type's own fields (after type, name and enabled) as parse reads them back.
    void (*write)(const LightSource&, OrderedJson&);
    /// One line for lists, after "type 'name' ": "at (1, 2, 3), I = (1, 1, 1)".
    std::string (*describe)(const LightSource&);
    /// Φ = ∫ I(ω) dω (E23) where a closed form exists; nullopt where the light's power is not finite.
    std::optional<Color> (*flux)(const LightSource&);
    /// Where the lab draws and drags it: a position, or for a light at infinity its direction l.
    Vec3 (*position)(const LightSource&);
    void (*setPosition)(LightSource&, const Vec3&);
    /// Its distance attenuation [kc, kl, kq] (E6), nullptr for a type without one.
    const Attenuation* (*attenuation)(const LightSource&);
};

/// Every type, in the order of LightSource's alternatives.
std::span<const LightType* const> lightTypes();
const LightType& lightTypeOf(const LightSource&);
/// The type whose scene-file name is `name`, or nullptr.
const LightType* findLightType(std::string_view name);

/// Each type's row (defined in its lights/<type>.cpp).
extern const LightType kPointLightType, kDirectionalLightType, kSpotLightType, kGoniometricLightType, kAreaLightType;

/// Shared field readers and writers of the rows.
Attenuation readAttenuation(FieldReader&);
OrderedJson vecJson(const Vec3&);
OrderedJson rgbJson(const Color&);
OrderedJson attenuationJson(const Attenuation&);
std::string vecText(const Vec3&);         ///< "(1, 2, 3)"
std::string intensityText(const Color&);  ///< "I = (1, 1, 1)"

}  // namespace lightlab::detail
