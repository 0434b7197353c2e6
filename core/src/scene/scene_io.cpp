// Scene files (docs/scene-format.md). Every field is read through FieldReader, so
// every error names the file, the field path and the value.
#include "lightlab/scene_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "field_reader.hpp"
#include "global_fields.hpp"
#include "lights/light_type.hpp"
#include "spectrum_fields.hpp"

namespace lightlab {

using detail::FieldReader;
using detail::Json;

namespace {

LocalizedText readText(FieldReader& r, const std::string& key) {
    LocalizedText text;
    if (!r.has(key)) return text;
    const Json& v = r.raw(key);
    if (v.is_string()) {
        text.en = v.get<std::string>();
        return text;
    }
    FieldReader t(v, r.file(), r.pathOf(key));
    text.en = t.string("en", "");
    text.de = t.string("de", "");
    t.finish("en, de");
    return text;
}

Camera readCamera(FieldReader& r) {
    Camera c;
    c.position = r.vec3("position", c.position);
    c.target = r.vec3("target", c.target);
    c.up = r.direction("up", c.up);
    c.fovDeg = r.numberInRange("fov_deg", c.fovDeg, 0, 179, true, "(0, 179]");
    c.orthoHeight = r.numberInRange("ortho_height", c.orthoHeight, 0, 1e9, true, "(0, 1e9]");
    const std::string projection = r.string("projection", "perspective");
    if (projection == "perspective")
        c.projection = Projection::Perspective;
    else if (projection == "orthographic")
        c.projection = Projection::Orthographic;
    else
        r.fail("projection",
               "\"" + projection + "\" is not a projection, expected \"perspective\" or \"orthographic\"");
    const std::string viewer = r.string("viewer", "local");
    if (auto v = parseViewerMode(viewer))
        c.viewer = *v;
    else
        r.fail("viewer", "\"" + viewer + "\" is not a viewer, expected \"local\" or \"infinite\"");
    if (!tryNormalize(c.target - c.position))
        r.fail("target", "equals the camera position, expected a target the camera can look at");
    if (glm::length(glm::cross(c.forward(), c.up)) < 1e-9)
        r.fail("up", "is parallel to the viewing direction, expected an up vector that is not");
    r.finish("position, target, up, fov_deg, ortho_height, projection, viewer");
    return c;
}

/// "\"point\", \"directional\", ... or \"area\"": the registry's type names for messages.
std::string lightTypeNamesForMessage() {
    const auto types = detail::lightTypes();
    std::string names;
    for (std::size_t i = 0; i < types.size(); ++i) {
        if (i > 0) names += i + 1 == types.size() ? " or " : ", ";
        names.append("\"").append(types[i]->name).append("\"");
    }
    return names;
}

Light readLight(const Json& json, const std::string& file, const std::string& path, int index) {
    FieldReader r(json, file, path);
    Light light;
    const std::string type = r.string("type");
    light.name = r.string("name", type + std::to_string(index));
    light.enabled = r.boolean("enabled", true);
    const detail::LightType* lightType = detail::findLightType(type);
    if (!lightType) r.fail("type", "\"" + type + "\" is not a light type, expected " + lightTypeNamesForMessage());
    std::string fields;
    light.source = lightType->parse(r, file, fields);  // the type's own fields: lights/<type>.cpp
    light.spectrum = detail::readSpectrum(r, "spectrum", SpectrumUse::Emission);
    r.finish("type, name, enabled, " + fields + ", spectrum");
    return light;
}

Material readMaterial(FieldReader& r) {
    Material m;
    m.diffuse = r.color("diffuse", m.diffuse);
    m.specular = r.color("specular", m.specular);
    m.shininess = r.numberInRange("shininess", m.shininess, 0, 1e9, false, "[0, 1e9]");
    m.diffuseSpectrum = detail::readSpectrum(r, "diffuse_spectrum", SpectrumUse::Reflectance);
    m.specularSpectrum = detail::readSpectrum(r, "specular_spectrum", SpectrumUse::Reflectance);
    r.finish("diffuse, specular, shininess, diffuse_spectrum, specular_spectrum");
    return m;
}

SceneObject readObject(const Json& json, const std::string& file, const std::string& path, int index) {
    FieldReader r(json, file, path);
    SceneObject object;
    const std::string shape = r.string("shape");
    object.name = r.string("name", shape + std::to_string(index));
    std::string fields = "name, shape, material, ";
    if (shape == "sphere") {
        Sphere s;
        s.center = r.vec3("center", s.center);
        s.radius = r.numberInRange("radius", s.radius, 0, 1e15, true, "(0, 1e15]");
        object.shape = s;
        fields += "center, radius";
    } else if (shape == "plane") {
        Plane p;
        p.point = r.vec3("point", p.point);
        p.normal = r.direction("normal", p.normal);
        p.halfSize = r.numberInRange("half_size", p.halfSize, 0, 1e15, false, "[0, 1e15] (0: infinite)");
        object.shape = p;
        fields += "point, normal, half_size";
    } else if (shape == "box") {
        Box b;
        b.center = r.vec3("center", b.center);
        b.size = r.vec3("size", b.size);
        if (!(b.size.x > 0 && b.size.y > 0 && b.size.z > 0))
            r.fail("size",
                   detail::describeValue(r.raw("size")) + " is not allowed, expected three positive edge lengths");
        object.shape = b;
        fields += "center, size";
    } else {
        r.fail("shape", "\"" + shape + "\" is not a shape, expected \"sphere\", \"plane\" or \"box\"");
    }
    if (r.has("material")) {
        FieldReader m(r.raw("material"), file, r.pathOf("material"));
        object.material = readMaterial(m);
    }
    r.finish(fields);
    return object;
}

template <class ReadOne> void readArray(FieldReader& r, const std::string& key, ReadOne readOne) {
    if (!r.has(key)) return;
    const Json& v = r.raw(key);
    if (!v.is_array())
        r.fail(key, detail::describeValue(v) + " is a " + detail::jsonTypeName(v) + ", expected an array [...]");
    for (std::size_t i = 0; i < v.size(); ++i) readOne(v[i], r.pathOf(key) + "[" + std::to_string(i) + "]", int(i));
}

Scene readScene(const Json& root, const std::string& file, const std::string& pathPrefix, bool allowVariants) {
    FieldReader r(root, file, pathPrefix);
    Scene scene;
    scene.sourceFile = file;
    scene.title = readText(r, "title");
    scene.description = readText(r, "description");
    if (r.has("camera")) {
        FieldReader c(r.raw("camera"), file, r.pathOf("camera"));
        scene.camera = readCamera(c);
    }
    if (r.has("image")) {
        FieldReader i(r.raw("image"), file, r.pathOf("image"));
        scene.width = i.integer("width", scene.width, 1, 16384);
        scene.height = i.integer("height", scene.height, 1, 16384);
        i.finish("width, height");
    }
    const std::string model = r.string("model", std::string(toString(scene.model)));
    if (auto m = parseLightingModel(model))
        scene.model = *m;
    else
        r.fail("model", "\"" + model + "\" is not a model, expected \"lambert\", \"phong\" or \"blinn-phong\"");
    const std::string display = r.string("display", std::string(toString(scene.display)));
    if (auto d = parseDisplayMode(display))
        scene.display = *d;
    else
        r.fail("display", "\"" + display + "\" is not a display step, expected \"clamp\" or \"preserve-hue\"");
    scene.ambient = r.color("ambient", scene.ambient);
    scene.background = r.color("background", scene.background);
    readArray(r, "lights", [&](const Json& j, const std::string& path, int i) {
        scene.lights.push_back(readLight(j, file, path, i));
    });
    readArray(r, "objects", [&](const Json& j, const std::string& path, int i) {
        scene.objects.push_back(readObject(j, file, path, i));
    });
    scene.spectral = detail::readSpectralSettings(r);
    detail::finishSpectralScene(scene, r);
    scene.global = detail::readGlobalSettings(r);
    // The global estimator shades in RGB (docs/global.md#conventions); per wavelength it is not defined.
    if (scene.global && scene.spectral)
        r.fail("global",
               "cannot be combined with spectra (a spectrum or a `spectral` object): the light beyond the "
               "local model is computed in RGB only");
    std::string fields =
        "title, description, camera, image, model, display, ambient, background, lights, objects, spectral, global";
    if (allowVariants) {
        fields += ", variants";
        Json base = root;
        base.erase("variants");
        readArray(r, "variants", [&](const Json& j, const std::string& path, int) {
            FieldReader v(j, file, path);
            SceneVariant variant;
            variant.name = v.string("name");
            variant.label = readText(v, "label");
            if (variant.label.en.empty()) variant.label.en = variant.name;
            Json patched = base;
            const Json& patch = v.raw("patch");
            if (!patch.is_object())
                v.fail("patch", detail::describeValue(patch) + " is a " + detail::jsonTypeName(patch) +
                                    ", expected an object (a JSON merge patch)");
            patched.merge_patch(patch);
            variant.scene = std::make_shared<Scene>(readScene(patched, file, v.pathOf("patch"), false));
            v.finish("name, label, patch");
            scene.variants.push_back(std::move(variant));
        });
    }
    r.finish(fields);
    return scene;
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix (it already says line and column).
std::string withoutExceptionId(const nlohmann::json::exception& e) {
    const std::string what = e.what();
    const auto close = what.find("] ");
    return close == std::string::npos ? what : what.substr(close + 2);
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& fileName) {
    Json root;
    try {
        root = Json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(fileName, "", "not valid JSON: " + withoutExceptionId(e));
    } catch (const nlohmann::json::out_of_range& e) {  // e.g. 1e999: too large for a double
        throw InputError(fileName, "", "not valid JSON: " + withoutExceptionId(e) + " (every number must be finite)");
    }
    try {
        return readScene(root, fileName, "", true);
    } catch (const nlohmann::json::exception& e) {  // a type the reader did not expect: still name the file
        throw InputError(fileName, "", std::string("unexpected JSON content: ") + e.what());
    }
}

Scene loadScene(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path, "", "is a folder, expected a scene file (.json)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot be opened for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), path);
}

}  // namespace lightlab
