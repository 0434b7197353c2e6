// Writing a scene back to JSON (the lab's "Save"). The output is read back by parseScene unchanged.
#include <fstream>

#include <nlohmann/json.hpp>

#include "lightlab/scene_io.hpp"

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
Json attenuation(const Attenuation& a) { return Json::array({a.constant, a.linear, a.quadratic}); }

Json lightJson(const Light& light) {
    Json j;
    j["type"] = std::string(lightTypeName(light));
    j["name"] = light.name;
    if (!light.enabled) j["enabled"] = false;
    std::visit(Overloaded{
                   [&](const PointLight& p) {
                       j["position"] = vec(p.position);
                       j["intensity"] = rgb(p.intensity);
                       j["attenuation"] = attenuation(p.attenuation);
                   },
                   [&](const DirectionalLight& d) {
                       j["direction"] = vec(d.direction);
                       j["intensity"] = rgb(d.intensity);
                   },
                   [&](const SpotLight& s) {
                       j["position"] = vec(s.position);
                       j["axis"] = vec(s.axis);
                       j["cutoff_deg"] = s.cutoffDeg;
                       j["exponent"] = s.exponent;
                       j["intensity"] = rgb(s.intensity);
                       j["attenuation"] = attenuation(s.attenuation);
                   },
                   [&](const GoniometricLight& g) {
                       j["position"] = vec(g.position);
                       j["axis"] = vec(g.axis);
                       j["phi_zero"] = vec(g.phiZero);
                       j["intensity"] = rgb(g.intensity);
                       j["attenuation"] = attenuation(g.attenuation);
                       if (!g.iesPath.empty()) {  // read back from the file, as the scene named it
                           j["ies"] = g.iesPath;
                           j["interpolation"] = std::string(toString(g.table.interpolation));
                           if (g.tiltDeg != 0) j["tilt_deg"] = g.tiltDeg;
                           return;
                       }
                       Json rows = Json::array();
                       for (std::size_t p = 0; p < g.table.phiDeg.size(); ++p) {
                           Json row = Json::array();
                           for (std::size_t t = 0; t < g.table.thetaDeg.size(); ++t) row.push_back(g.table.at(p, t));
                           rows.push_back(row);
                       }
                       j["table"] = Json{{"theta_deg", g.table.thetaDeg}, {"phi_deg", g.table.phiDeg}, {"values", rows},
                                         {"interpolation", std::string(toString(g.table.interpolation))}};
                       if (g.table.system != PhotometricSystem::TypeC) j["table"]["system"] = std::string(toString(g.table.system));
                   },
                   [&](const AreaLight& a) {
                       j["shape"] = std::string(toString(a.shape));
                       switch (a.shape) {
                           case AreaShape::Rectangle:
                               j["center"] = vec(a.center);
                               j["u"] = vec(a.edgeU);
                               j["v"] = vec(a.edgeV);
                               break;
                           case AreaShape::Disk:
                               j["center"] = vec(a.center);
                               j["normal"] = vec(a.diskNormal);
                               j["radius"] = a.radius;
                               break;
                           case AreaShape::Polygon: {
                               Json vertices = Json::array();
                               for (const Point3& p : a.corners()) vertices.push_back(vec(p));
                               j["vertices"] = vertices;
                               break;
                           }
                       }
                       j["radiance"] = rgb(a.radiance);
                       j["samples"] = a.samples;
                       j["two_sided"] = a.twoSided;
                       j["estimator"] = std::string(toString(a.diffuseEstimator));
                       j["specular_estimator"] = std::string(toString(a.specularEstimator));
                   },
               },
               light.kind);
    return j;
}

Json objectJson(const SceneObject& o) {
    Json j;
    j["name"] = o.name;
    j["shape"] = std::string(shapeName(o.shape));
    std::visit(Overloaded{
                   [&](const Sphere& s) { j["center"] = vec(s.center); j["radius"] = s.radius; },
                   [&](const Plane& p) { j["point"] = vec(p.point); j["normal"] = vec(p.normal); j["half_size"] = p.halfSize; },
                   [&](const Box& b) { j["center"] = vec(b.center); j["size"] = vec(b.size); },
               },
               o.shape);
    j["material"] = Json{{"diffuse", rgb(o.material.diffuse)}, {"specular", rgb(o.material.specular)},
                         {"shininess", o.material.shininess}};
    return j;
}
}  // namespace

std::string sceneToJson(const Scene& scene) {
    Json j;
    if (!scene.title.en.empty()) j["title"] = text(scene.title);
    if (!scene.description.en.empty()) j["description"] = text(scene.description);
    const Camera& c = scene.camera;
    j["camera"] = Json{{"position", vec(c.position)}, {"target", vec(c.target)}, {"up", vec(c.up)},
                       {"fov_deg", c.fovDeg}, {"ortho_height", c.orthoHeight},
                       {"projection", std::string(toString(c.projection))}, {"viewer", std::string(toString(c.viewer))}};
    j["image"] = Json{{"width", scene.width}, {"height", scene.height}};
    j["model"] = std::string(toString(scene.model));
    j["display"] = std::string(toString(scene.display));
    j["ambient"] = rgb(scene.ambient);
    j["background"] = rgb(scene.background);
    j["lights"] = Json::array();
    for (const auto& l : scene.lights) j["lights"].push_back(lightJson(l));
    j["objects"] = Json::array();
    for (const auto& o : scene.objects) j["objects"].push_back(objectJson(o));
    return j.dump(2) + "\n";
}

void saveScene(const Scene& scene, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw InputError(path, "", "cannot be opened for writing");
    out << sceneToJson(scene);
    if (!out) throw InputError(path, "", "could not be written completely");
}

}  // namespace lightlab
