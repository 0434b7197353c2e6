// The table of light types (light_type.hpp) and what its rows share.
#include "light_type.hpp"

#include <array>
#include <cstdio>
#include <variant>

namespace lightlab::detail {

namespace {
/// In the order of LightSource's alternatives: lightTypeOf indexes it with the variant's index.
const std::array<const LightType*, 5> kLightTypes = {&kPointLightType, &kDirectionalLightType, &kSpotLightType,
                                                     &kGoniometricLightType, &kAreaLightType};
static_assert(std::variant_size_v<LightSource> == 5, "every alternative of LightSource has a row in kLightTypes");
}  // namespace

std::span<const LightType* const> lightTypes() { return kLightTypes; }

const LightType& lightTypeOf(const LightSource& source) { return *kLightTypes[source.index()]; }

const LightType* findLightType(std::string_view name) {
    for (const LightType* type : kLightTypes)
        if (type->name == name) return type;
    return nullptr;
}

Attenuation readAttenuation(FieldReader& r) {
    Attenuation a;
    if (!r.has("attenuation")) return a;
    const Json& v = r.raw("attenuation");
    if (!v.is_array() || v.size() != 3)
        r.fail("attenuation", describeValue(v) + " is not allowed, expected [kc, kl, kq]");
    const Vec3 k = r.vec3("attenuation");
    if (k.x < 0 || k.y < 0 || k.z < 0)
        r.fail("attenuation", describeValue(v) + " has a negative coefficient, expected kc, kl, kq >= 0");
    if (k.x == 0 && k.y == 0 && k.z == 0)
        r.fail("attenuation", "[0, 0, 0] would divide by zero, expected at least one of kc, kl, kq > 0");
    a.constant = k.x;
    a.linear = k.y;
    a.quadratic = k.z;
    return a;
}

OrderedJson vecJson(const Vec3& v) { return OrderedJson::array({v.x, v.y, v.z}); }
OrderedJson rgbJson(const Color& c) { return OrderedJson::array({c.r, c.g, c.b}); }
OrderedJson attenuationJson(const Attenuation& a) { return OrderedJson::array({a.constant, a.linear, a.quadratic}); }

std::string vecText(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

std::string intensityText(const Color& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "I = (%g, %g, %g)", c.r, c.g, c.b);
    return buf;
}

}  // namespace lightlab::detail
