#include "scene_argument.hpp"

#include <filesystem>

#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

namespace lightlab::cli {

Scene loadSceneArgument(const std::string& pathOrPreset, const std::string& variant) {
    std::error_code ec;
    const bool isFile = std::filesystem::exists(pathOrPreset, ec) || pathOrPreset.find('/') != std::string::npos ||
                        pathOrPreset.ends_with(".json");
    Scene scene = loadScene(isFile ? pathOrPreset : presetPath(pathOrPreset));
    if (variant.empty()) return scene;
    const SceneVariant* v = scene.findVariant(variant);
    if (!v) {
        std::string names;
        for (const auto& candidate : scene.variants) names += (names.empty() ? "" : ", ") + candidate.name;
        throw InputError(scene.sourceFile, "--variant",
                         "'" + variant + "' is not a variant of this scene" +
                             (names.empty() ? std::string(" (it has none)") : ", expected one of: " + names));
    }
    return *v->scene;
}

}  // namespace lightlab::cli
