#pragma once
/// \file scene.hpp
/// A scene: camera, image size, model, display step, ambient light, lights, objects
/// (the file format is docs/scene-format.md; docs/design.md#scene-json).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lightlab/camera.hpp"
#include "lightlab/geometry.hpp"
#include "lightlab/global/global_settings.hpp"
#include "lightlab/lighting_model.hpp"
#include "lightlab/lights/light.hpp"

namespace lightlab {

/// Text in English and (optionally) German; `get("de")` falls back to English.
struct LocalizedText {
    std::string en, de;
    const std::string& get(std::string_view lang) const { return (lang == "de" && !de.empty()) ? de : en; }
};

struct Scene;

/// A named variation of a scene (for side-by-side comparisons and the Phong table): the scene file's
/// `variants[i]`, a JSON merge patch applied to the scene, parsed into a whole scene.
struct SceneVariant {
    std::string name;
    LocalizedText label;
    std::shared_ptr<const Scene> scene;
};

struct Scene {
    LocalizedText title, description;
    Camera camera;
    int width = 512, height = 512;
    LightingModel model = LightingModel::BlinnPhong;
    DisplayMode display = DisplayMode::Clamp;
    Color ambient{0, 0, 0};     ///< I_a
    Color background{0, 0, 0};  ///< displayed where no object is hit
    std::vector<Light> lights;
    std::vector<SceneObject> objects;
    std::vector<SceneVariant> variants;
    /// Present in a scene with spectra: it is then shaded per wavelength (E34, docs/spectral.md#scenes).
    std::optional<SpectralSettings> spectral;
    /// Present in a scene that goes beyond the local model: shadows, interreflection (docs/global.md).
    /// Only the global renderer reads it; every local result ignores it.
    std::optional<::lightlab::global::GlobalSettings> global;
    std::string sourceFile;  ///< where it was loaded from (for messages)

    /// The variant with this name, or nullptr.
    const SceneVariant* findVariant(std::string_view name) const;
    /// The index of the object with this name, or -1.
    int findObject(std::string_view name) const;
};

}  // namespace lightlab
