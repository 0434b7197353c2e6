#pragma once
// Small builders for scenes in tests.
#include "lightlab/scene.hpp"

namespace testing_helpers {

inline lightlab::Light pointLight(const std::string& name, lightlab::Vec3 p, lightlab::Color I,
                                  lightlab::Attenuation a = {}) {
    lightlab::PointLight light;
    light.position = p;
    light.intensity = I;
    light.attenuation = a;
    return {name, light, true, {}};
}
inline lightlab::Light directionalLight(const std::string& name, lightlab::Vec3 towardLight, lightlab::Color I) {
    lightlab::DirectionalLight light;
    light.direction = glm::normalize(towardLight);
    light.intensity = I;
    return {name, light, true, {}};
}
inline lightlab::Light spotLight(const std::string& name, lightlab::Vec3 p, lightlab::Vec3 axis, double cutoffDeg,
                                 double exponent, lightlab::Color I, lightlab::Attenuation a = {}) {
    lightlab::SpotLight light;
    light.position = p;
    light.axis = glm::normalize(axis);
    light.cutoffDeg = cutoffDeg;
    light.exponent = exponent;
    light.intensity = I;
    light.attenuation = a;
    return {name, light, true, {}};
}
inline lightlab::Material material(lightlab::Color rd, lightlab::Color rs, double shininess) {
    lightlab::Material m;
    m.diffuse = rd;
    m.specular = rs;
    m.shininess = shininess;
    return m;
}

}  // namespace testing_helpers
