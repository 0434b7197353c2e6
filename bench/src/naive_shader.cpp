// The naive baseline (naive_shader.hpp). Deliberately plain: this is the code the fast path's
// speed-up is quoted against, so it must be what a student would write, not a strawman and not
// a tuned kernel. Each light is read straight from the scene, each vector is normalised where the
// lecture normalises it, each power is std::pow.
#include "naive_shader.hpp"

#include <cmath>
#include <glm/glm.hpp>

namespace lightlab::bench {

bool naiveSupports(const Scene& scene) {
    for (const Light& light : scene.lights) {
        const bool known = std::holds_alternative<PointLight>(light.source) ||
                           std::holds_alternative<DirectionalLight>(light.source) ||
                           std::holds_alternative<SpotLight>(light.source);
        if (!known) return false;
    }
    return true;
}

void shadeNaive(const Scene& scene, const HitBuffer& hits, std::vector<Color>& out) {
    out.assign(hits.pixels.size(), scene.background);
    const glm::vec3 eyePosition(scene.camera.position);
    const glm::vec3 backward(scene.camera.backward());
    const glm::vec3 ambient(scene.ambient.r, scene.ambient.g, scene.ambient.b);
    for (std::size_t i = 0; i < hits.pixels.size(); ++i) {
        const PixelHit& pixel = hits.pixels[i];
        if (!pixel.hit()) continue;
        const Material& material = scene.objects[std::size_t(pixel.object)].material;
        const glm::vec3 rd(material.diffuse.r, material.diffuse.g, material.diffuse.b);
        const glm::vec3 rs(material.specular.r, material.specular.g, material.specular.b);
        const float shininess = float(material.shininess);
        const glm::vec3 x(pixel.position);
        const glm::vec3 n = glm::normalize(glm::vec3(pixel.normal));
        const glm::vec3 e = scene.camera.viewer == ViewerMode::Infinite ? backward : glm::normalize(eyePosition - x);

        glm::vec3 color = rd * ambient;  // I = r_d I_a + ...
        for (const Light& light : scene.lights) {
            if (!light.enabled) continue;
            glm::vec3 l, intensity;
            float attenuation = 1, spot = 1;
            if (const auto* d = std::get_if<DirectionalLight>(&light.source)) {
                l = glm::normalize(glm::vec3(d->direction));
                intensity = glm::vec3(d->intensity.r, d->intensity.g, d->intensity.b);
            } else if (const auto* p = std::get_if<PointLight>(&light.source)) {
                const glm::vec3 toLight = glm::vec3(p->position) - x;
                const float distance = glm::length(toLight);
                l = toLight / distance;
                attenuation = 1.0f / float(p->attenuation.constant + p->attenuation.linear * distance +
                                           p->attenuation.quadratic * distance * distance);
                intensity = glm::vec3(p->intensity.r, p->intensity.g, p->intensity.b);
            } else if (const auto* s = std::get_if<SpotLight>(&light.source)) {
                const glm::vec3 toLight = glm::vec3(s->position) - x;
                const float distance = glm::length(toLight);
                l = toLight / distance;
                attenuation = 1.0f / float(s->attenuation.constant + s->attenuation.linear * distance +
                                           s->attenuation.quadratic * distance * distance);
                const float cosAlpha = glm::dot(glm::normalize(glm::vec3(s->axis)), -l);
                if (s->cutoffDeg < 180 && cosAlpha < std::cos(glm::radians(float(s->cutoffDeg)))) continue;
                spot = std::pow(std::max(cosAlpha, 0.0f), float(s->exponent));
                intensity = glm::vec3(s->intensity.r, s->intensity.g, s->intensity.b);
            } else {
                continue;  // goniometric and area lights are not in the student's loop (naiveSupports)
            }
            const float nl = glm::dot(n, l);
            if (nl <= 0) continue;  // light behind the surface
            const glm::vec3 f = intensity * attenuation * spot;
            color += f * rd * nl;
            float specular = 0;
            if (scene.model == LightingModel::Phong) {
                const glm::vec3 r = glm::reflect(-l, n);
                specular = std::pow(std::max(glm::dot(r, e), 0.0f), shininess);
            } else if (scene.model == LightingModel::BlinnPhong) {
                const glm::vec3 h = glm::normalize(l + e);
                specular = std::pow(std::max(glm::dot(n, h), 0.0f), shininess);
            }
            color += f * rs * specular;
        }
        out[i] = Color(color.r, color.g, color.b);
    }
}

}  // namespace lightlab::bench
