#include "app/state/scene_session.hpp"

#include <exception>

#include "app/i18n/i18n.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

namespace lightlab::lab {

namespace {
void adopt(LabState& state, Scene scene, const std::string& path, const std::string& presetName) {
    state.loaded = scene;
    state.scene = std::move(scene);
    state.scenePath = path;
    state.presetName = presetName;
    state.variant = -1;
    state.pins.clear();
    state.selectedPin = -1;
    state.hover.reset();
    state.step = 0;
    state.selectedLight = 0;
    state.error.clear();
    state.compare = CompareSelection{};
    state.compare.a = state.scene.variants.size() >= 2 ? 0 : -1;
    state.compare.b = state.scene.variants.size() >= 2 ? 1 : (state.scene.variants.empty() ? -1 : 0);
    state.revisions.geometryChanged();
}
}  // namespace

bool openSceneFile(LabState& state, const std::string& path, const std::string& presetName) {
    try {
        adopt(state, loadScene(path), path, presetName);
        return true;
    } catch (const std::exception& e) {
        // Keep the current scene: the message names file, field and value (core's InputError).
        state.error = e.what();
        return false;
    }
}

bool openPreset(LabState& state, const std::string& name) {
    try {
        const std::string path = presetPath(name);
        std::string stem = name;
        return openSceneFile(state, path, stem);
    } catch (const std::exception& e) {
        state.error = e.what();
        return false;
    }
}

void selectVariant(LabState& state, int variant) {
    if (variant < -1 || variant >= int(state.loaded.variants.size())) return;
    state.variant = variant;
    if (variant < 0) {
        state.scene = state.loaded;
    } else {
        state.scene = *state.loaded.variants[std::size_t(variant)].scene;
        // The variant's scene is whole, but its own variants list is the file's one (for compare).
        state.scene.variants = state.loaded.variants;
        state.scene.title = state.loaded.title;
        state.scene.description = state.loaded.description;
    }
    if (state.selectedLight >= int(state.scene.lights.size())) state.selectedLight = 0;
    state.revisions.geometryChanged();
    retracePins(state);
}

bool saveSceneFile(LabState& state, const std::string& path) {
    try {
        saveScene(state.scene, path);
        state.status = path;
        state.error.clear();
        return true;
    } catch (const std::exception& e) {
        state.error = e.what();
        return false;
    }
}

void resetCamera(LabState& state) {
    const Scene& source = state.variant >= 0 ? *state.loaded.variants[std::size_t(state.variant)].scene : state.loaded;
    state.scene.camera = source.camera;
    state.revisions.geometryChanged();
}

bool pinPixel(LabState& state, int px, int py, bool addToPins) {
    if (px < 0 || py < 0 || px >= state.scene.width || py >= state.scene.height) return false;
    Pin pin{px, py, tracePixel(state.scene, px, py, state.scene.width, state.scene.height)};
    if (addToPins || state.pins.empty()) {
        state.pins.push_back(pin);
        state.selectedPin = int(state.pins.size()) - 1;
    } else {
        const int target = state.selectedPin >= 0 ? state.selectedPin : 0;
        state.pins[std::size_t(target)] = pin;
        state.selectedPin = target;
    }
    state.step = 0;
    return true;
}

void retracePins(LabState& state) {
    for (Pin& pin : state.pins)
        pin.hit = tracePixel(state.scene, pin.px, pin.py, state.scene.width, state.scene.height);
}

const Scene& compareScene(const LabState& state, int side) {
    if (side >= 0 && side < int(state.loaded.variants.size())) return *state.loaded.variants[std::size_t(side)].scene;
    return state.scene;
}

std::string variantLabel(const LabState& state, int side, const Translator& tr) {
    if (side >= 0 && side < int(state.loaded.variants.size()))
        return state.loaded.variants[std::size_t(side)].label.get(langCode(tr.lang()));
    return tr("compare.current");
}

}  // namespace lightlab::lab
