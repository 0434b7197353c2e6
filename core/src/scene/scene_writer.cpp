// Writing a scene back to JSON (the lab's "Save"). The output is read back by parseScene unchanged.
#include <fstream>

#include <nlohmann/json.hpp>

#include "global_fields.hpp"
#include "lightlab/scene_io.hpp"
#include "lights/light_type.hpp"
#include "spectrum_fields.hpp"

namespace lightlab {

namespace {
using Json = nlohmann::ordered_json;

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
Json rgb(const Color& c) { return Json::array({c.r, c.g, c.b}); }
Json text(const LocalizedText& t) {
    if (t.de.empty()) return t.en;
    return Json{{"en", t.en}, {"de", t.de}};
}

Json lightJson(const Light& light) {
    Json j;
    j["type"] = std::string(lightTypeName(light));
    j["name"] = light.name;
    if (!light.enabled) j["enabled"] = false;
    detail::lightTypeOf(light.source).write(light.source, j);  // the type's own fields: lights/<type>.cpp
    if (light.spectrum) j["spectrum"] = detail::spectrumJson(*light.spectrum);
    return j;
}

Json objectJson(const SceneObject& o) {
    Json j;
    j["name"] = o.name;
    j["shape"] = std::string(shapeName(o.shape));
    std::visit(Overloaded{
                   [&](const Sphere& s) {
                       j["center"] = vec(s.center);
                       j["radius"] = s.radius;
                   },
                   [&](const Plane& p) {
                       j["point"] = vec(p.point);
                       j["normal"] = vec(p.normal);
                       j["half_size"] = p.halfSize;
                   },
                   [&](const Box& b) {
                       j["center"] = vec(b.center);
                       j["size"] = vec(b.size);
                   },
               },
               o.shape);
    j["material"] = Json{{"diffuse", rgb(o.material.diffuse)},
                         {"specular", rgb(o.material.specular)},
                         {"shininess", o.material.shininess}};
    if (o.material.diffuseSpectrum)
        j["material"]["diffuse_spectrum"] = detail::spectrumJson(*o.material.diffuseSpectrum);
    if (o.material.specularSpectrum)
        j["material"]["specular_spectrum"] = detail::spectrumJson(*o.material.specularSpectrum);
    return j;
}
}  // namespace

std::string sceneToJson(const Scene& scene) {
    Json j;
    if (!scene.title.en.empty()) j["title"] = text(scene.title);
    if (!scene.description.en.empty()) j["description"] = text(scene.description);
    const Camera& c = scene.camera;
    j["camera"] = Json{{"position", vec(c.position)},
                       {"target", vec(c.target)},
                       {"up", vec(c.up)},
                       {"fov_deg", c.fovDeg},
                       {"ortho_height", c.orthoHeight},
                       {"projection", std::string(toString(c.projection))},
                       {"viewer", std::string(toString(c.viewer))}};
    j["image"] = Json{{"width", scene.width}, {"height", scene.height}};
    j["model"] = std::string(toString(scene.model));
    j["display"] = std::string(toString(scene.display));
    j["ambient"] = rgb(scene.ambient);
    j["background"] = rgb(scene.background);
    j["lights"] = Json::array();
    for (const auto& l : scene.lights) j["lights"].push_back(lightJson(l));
    j["objects"] = Json::array();
    for (const auto& o : scene.objects) j["objects"].push_back(objectJson(o));
    if (scene.spectral) j["spectral"] = detail::spectralSettingsJson(*scene.spectral);
    if (scene.global) j["global"] = detail::globalSettingsJson(*scene.global);
    return j.dump(2) + "\n";
}

void saveScene(const Scene& scene, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw InputError(path, "", "cannot be opened for writing");
    out << sceneToJson(scene);
    if (!out) throw InputError(path, "", "could not be written completely");
}

}  // namespace lightlab
