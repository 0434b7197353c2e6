// A light's name-independent questions, answered by its type's row (light_type.hpp).
#include "lightlab/lights/light.hpp"

#include <sstream>
#include <type_traits>

#include "light_type.hpp"

namespace lightlab {

std::string_view lightTypeName(const Light& light) { return detail::lightTypeOf(light.source).name; }

std::string describe(const Light& light) {
    std::ostringstream out;
    out << lightTypeName(light) << " '" << light.name << "' "
        << detail::lightTypeOf(light.source).describe(light.source);
    if (!light.enabled) out << " [off]";
    return out.str();
}

bool isAtInfinity(const Light& light) { return std::holds_alternative<DirectionalLight>(light.source); }

Vec3 lightPositionOrDirection(const Light& light) { return detail::lightTypeOf(light.source).position(light.source); }

void setLightPositionOrDirection(Light& light, const Vec3& v) {
    detail::lightTypeOf(light.source).setPosition(light.source, v);
}

Color lightColour(const Light& light) {
    return std::visit(
        [](const auto& l) {
            if constexpr (std::is_same_v<std::decay_t<decltype(l)>, AreaLight>)
                return l.radiance;
            else
                return l.intensity;
        },
        light.source);
}

void setLightColour(Light& light, const Color& c) {
    std::visit(
        [&](auto& l) {
            if constexpr (std::is_same_v<std::decay_t<decltype(l)>, AreaLight>)
                l.radiance = c;
            else
                l.intensity = c;
        },
        light.source);
}

const Attenuation* attenuationOf(const Light& light) {
    return detail::lightTypeOf(light.source).attenuation(light.source);
}

std::optional<Color> emittedFlux(const Light& light) { return detail::lightTypeOf(light.source).flux(light.source); }

}  // namespace lightlab
