// Switched off, the model is the local one bit for bit (docs/global.md#off): a scene's `global` field
// changes no local render, and the global estimator with no shadows and no bounces reproduces the
// explained path's image exactly, for every preset and variant.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "lightlab/global/progressive_render.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/render.hpp"
#include "lightlab/scene_io.hpp"

using namespace lightlab;

namespace {
std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
/// Every preset and each of its variants, at a small size (the comparison is per pixel either way).
std::vector<Scene> everyPresetScene(bool withGlobalField) {
    std::vector<Scene> scenes;
    for (const PresetInfo& preset : listPresets()) {
        nlohmann::json j = nlohmann::json::parse(readFile(preset.path));
        if (withGlobalField && !j.contains("spectral") && !j.contains("global"))
            j["global"] = {{"shadows", true}, {"bounces", -1}};
        Scene scene;
        try {
            scene = parseScene(j.dump(), preset.path);
        } catch (const InputError&) {  // a preset with spectra (those cannot have `global`)
            REQUIRE(withGlobalField);
            scene = loadScene(preset.path);
        }
        std::vector<Scene> all{scene};
        for (const SceneVariant& v : scene.variants) all.push_back(*v.scene);
        for (Scene& s : all) {
            s.width = std::min(s.width, 40);
            s.height = std::min(s.height, 40);
            scenes.push_back(std::move(s));
        }
    }
    return scenes;
}
}  // namespace

TEST_CASE("off: a `global` field changes no local render of any preset") {
    const auto plain = everyPresetScene(false), marked = everyPresetScene(true);
    REQUIRE(plain.size() == marked.size());
    REQUIRE(plain.size() > 15);
    for (std::size_t i = 0; i < plain.size(); ++i) {
        INFO(plain[i].sourceFile);
        const HitBuffer hits = traceHitBuffer(plain[i], plain[i].width, plain[i].height);
        const RenderedImage a = renderImage(plain[i], hits, Term::Total);
        const RenderedImage b = renderImage(marked[i], traceHitBuffer(marked[i], plain[i].width, plain[i].height));
        REQUIRE(a.linear == b.linear);
        REQUIRE(a.rgba8 == b.rgba8);
    }
}

TEST_CASE("off: without shadows and bounces the estimator is the explained path bit for bit") {
    global::GlobalSettings local;
    local.shadows = false;
    local.bounces = 0;
    local.ambient = true;
    int compared = 0;
    for (const Scene& scene : everyPresetScene(false)) {
        if (scene.spectral) continue;  // shaded per wavelength; the estimator is RGB (docs/global.md#conventions)
        INFO(scene.sourceFile);
        const HitBuffer hits = traceHitBuffer(scene, scene.width, scene.height);
        const RenderedImage reference = renderImage(scene, hits, Term::Total);
        global::ProgressiveRender render(scene, local);
        render.addPasses(1);
        REQUIRE(render.mean() == reference.linear);
        REQUIRE(toRgba8(scene, render.hits(), render.mean(), Term::Total) == reference.rgba8);
        ++compared;
    }
    REQUIRE(compared > 10);
}
