// fuzz_scene's property: any bytes as a scene file (fuzz_checks.hpp).
#include <cmath>
#include <string>
#include <typeinfo>

#include "fuzz_checks.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"
#include "lightlab/shade_explained.hpp"

namespace fuzzcheck {

using namespace lightlab;

namespace {

const char* kFileName = "fuzz.json";

[[noreturn]] void fail(const std::string& what) { throw Violation(what); }

void requireVec(const Vec3& v, const std::string& what) {
    if (!isFinite(v)) fail(what + " is not finite after a successful parse");
    for (int i = 0; i < 3; ++i)
        if (std::abs(v[i]) > 1e15) fail(what + " has a component beyond 1e15 after a successful parse");
}
void requireUnit(const Vec3& v, const std::string& what) {
    requireVec(v, what);
    if (std::abs(glm::length(v) - 1) > 1e-12) fail(what + " is not unit length after a successful parse");
}
void requireColor(const Color& c, const std::string& what) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(c[i]) || c[i] < 0 || c[i] > 1e30)
            fail(what + " has a channel outside [0, 1e30] after a successful parse");
}
void requireAttenuation(const Attenuation& a, const std::string& what) {
    if (!(a.constant >= 0 && a.linear >= 0 && a.quadratic >= 0) ||
        (a.constant == 0 && a.linear == 0 && a.quadratic == 0))
        fail(what + ".attenuation is negative or all zero after a successful parse");
}

/// The ranges docs/scene-format.md and docs/numerics.md promise for a scene that was read.
void requireSceneRanges(const Scene& scene) {
    requireVec(scene.camera.position, "camera.position");
    requireVec(scene.camera.target, "camera.target");
    requireUnit(scene.camera.up, "camera.up");
    if (!(scene.camera.fovDeg > 0 && scene.camera.fovDeg <= 179)) fail("camera.fov_deg out of (0, 179]");
    if (scene.width < 1 || scene.height < 1 || scene.width > 16384 || scene.height > 16384)
        fail("image size out of range");
    requireColor(scene.ambient, "ambient");
    requireColor(scene.background, "background");
    for (std::size_t j = 0; j < scene.lights.size(); ++j) {
        const std::string at = "lights[" + std::to_string(j) + "]";
        const LightSource& kind = scene.lights[j].source;
        if (const auto* p = std::get_if<PointLight>(&kind)) {
            requireVec(p->position, at + ".position");
            requireColor(p->intensity, at + ".intensity");
            requireAttenuation(p->attenuation, at);
        } else if (const auto* d = std::get_if<DirectionalLight>(&kind)) {
            requireUnit(d->direction, at + ".direction");
            requireColor(d->intensity, at + ".intensity");
        } else if (const auto* s = std::get_if<SpotLight>(&kind)) {
            requireVec(s->position, at + ".position");
            requireUnit(s->axis, at + ".axis");
            if (!(s->cutoffDeg > 0 && s->cutoffDeg <= 180)) fail(at + ".cutoff_deg out of (0, 180]");
            if (!(s->exponent >= 0 && s->exponent <= 1e9)) fail(at + ".exponent out of [0, 1e9]");
            requireColor(s->intensity, at + ".intensity");
            requireAttenuation(s->attenuation, at);
        } else if (const auto* g = std::get_if<GoniometricLight>(&kind)) {
            requireVec(g->position, at + ".position");
            requireUnit(g->axis, at + ".axis");
            requireUnit(g->phiZero, at + ".phi_zero");
            requireColor(g->intensity, at + ".intensity");
            for (double v : g->table.values)
                if (!std::isfinite(v) || v < 0) fail(at + ".table has a value that is negative or not finite");
        } else if (const auto* a = std::get_if<AreaLight>(&kind)) {
            requireVec(a->center, at + ".center");
            requireColor(a->radiance, at + ".radiance");
            if (!(a->area() > 0) || !std::isfinite(a->area())) fail(at + " has no finite positive area");
            if (a->samples < 1) fail(at + ".samples < 1");
        }
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Material& m = scene.objects[i].material;
        const std::string at = "objects[" + std::to_string(i) + "].material";
        requireColor(m.diffuse, at + ".diffuse");
        requireColor(m.specular, at + ".specular");
        if (!(m.shininess >= 0 && m.shininess <= 1e9)) fail(at + ".shininess out of [0, 1e9]");
    }
}

/// A few pixels through the whole pipeline (hit buffer, explained double and float): all finite.
void requireFiniteShading(const Scene& scene) {
    const HitBuffer hits = traceHitBuffer(scene, 3, 3);
    std::vector<Color> out;
    shadeBufferExplained(scene, hits, lightlab::Term::Total, out);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!isFinite(out[i])) fail("pixel " + std::to_string(i) + " of the explained double path is not finite");
        const PixelHit& px = hits.pixels[i];
        if (!px.hit()) continue;
        const auto f = shadeExplained(scene, SurfacePointT<float>{glm::vec3(px.position), glm::vec3(px.normal),
                                                                  scene.objects[std::size_t(px.object)].material});
        if (!isFinite(f.total)) fail("pixel " + std::to_string(i) + " of the explained float path is not finite");
    }
}

void checkScene(const Scene& scene) {
    requireSceneRanges(scene);
    // What the lab saves must load again (scene_io.hpp: "round-trips through parseScene").
    std::string written;
    try {
        written = sceneToJson(scene);
        parseScene(written, "written.json");
    } catch (const std::exception& e) {
        fail(std::string("a scene that was read does not read back after sceneToJson: ") + e.what());
    }
    requireFiniteShading(scene);
}

}  // namespace

void requireClearInputError(const std::exception& e, const std::string& fileName) {
    const auto* input = dynamic_cast<const InputError*>(&e);
    if (!input) fail(std::string("threw ") + typeid(e).name() + " instead of InputError: " + e.what());
    const std::string what = input->what();
    if (input->file().empty()) fail("InputError without a file: " + what);
    // A NUL anywhere (an IES file's TILT=<file> name once carried one from the input) would end what()
    // early; the readers write control characters as \xNN (fuzz/regressions/ies/nul-*).
    if (input->file().find('\0') != std::string::npos) fail("InputError's file name holds a NUL: " + what);
    const std::string& file = input->file();
    if (what.rfind(file, 0) != 0) fail("InputError message does not start with the file: " + what);
    // A field (or line) must be named, unless the problem is the file as a whole.
    const bool wholeFile =
        what.find("not valid JSON") != std::string::npos || what.find("is empty") != std::string::npos ||
        what.find("no such file") != std::string::npos || what.find("cannot be opened") != std::string::npos ||
        what.find("is a folder") != std::string::npos;
    if (input->file() == fileName && input->field().empty() && !wholeFile)
        fail("InputError names no field or line, though the problem is not the whole file: " + what);
    // Something must follow "file: field: ".
    if (what.size() < input->file().size() + input->field().size() + 5) fail("InputError says too little: " + what);
}

void checkSceneText(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        scene = parseScene(text, kFileName);
    } catch (const std::exception& e) {
        requireClearInputError(e, kFileName);
        return;
    }
    checkScene(scene);
    for (const SceneVariant& v : scene.variants) checkScene(*v.scene);
}

}  // namespace fuzzcheck
