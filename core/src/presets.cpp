#include "lightlab/presets.hpp"

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "lightlab/scene_io.hpp"

#ifndef LIGHTLAB_SCENES_DIR
#define LIGHTLAB_SCENES_DIR "scenes"
#endif
#ifndef LIGHTLAB_SCENES_FROM_BIN
#define LIGHTLAB_SCENES_FROM_BIN "../share/lightlab/scenes"
#endif

namespace fs = std::filesystem;

namespace lightlab {

namespace {
fs::path executableDirectory() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

/// "03-phong-table" -> "phong-table": the two-digit prefix only orders the list.
std::string stripOrderPrefix(const std::string& stem) {
    if (stem.size() > 3 && std::isdigit((unsigned char)stem[0]) && std::isdigit((unsigned char)stem[1]) &&
        stem[2] == '-')
        return stem.substr(3);
    return stem;
}
}  // namespace

std::string presetsDirectory() {
    if (const char* env = std::getenv("LIGHTLAB_SCENES")) return env;
    // Installed (cmake --install: bin/lightlab and share/lightlab/scenes), then the source tree this
    // program was built from (a build-tree run), then the source tree beside build/bin.
    const fs::path exeDir = executableDirectory();
    std::error_code ec;
    if (!exeDir.empty() && fs::is_directory(exeDir / LIGHTLAB_SCENES_FROM_BIN, ec))
        return fs::weakly_canonical(exeDir / LIGHTLAB_SCENES_FROM_BIN).string();
    if (fs::is_directory(LIGHTLAB_SCENES_DIR, ec)) return LIGHTLAB_SCENES_DIR;
    if (!exeDir.empty() && fs::is_directory(exeDir / "../../scenes", ec))
        return fs::weakly_canonical(exeDir / "../../scenes").string();
    return LIGHTLAB_SCENES_DIR;
}

std::vector<PresetInfo> listPresets() {
    std::vector<PresetInfo> presets;
    const fs::path dir = presetsDirectory();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(dir.string(), "", "the presets folder does not exist (set $LIGHTLAB_SCENES)");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
        Scene scene = loadScene(file.string());
        presets.push_back({stripOrderPrefix(file.stem().string()), file.string(), scene.title, scene.description});
    }
    return presets;
}

std::string presetPath(const std::string& name) {
    const fs::path dir = presetsDirectory();
    std::error_code ec;
    if (fs::is_directory(dir, ec)) {
        for (const auto& entry : fs::directory_iterator(dir)) {
            const std::string stem = entry.path().stem().string();
            if (entry.path().extension() == ".json" && (stem == name || stripOrderPrefix(stem) == name))
                return entry.path().string();
        }
    }
    throw InputError("--preset", "",
                     "no preset named '" + name + "' in " + dir.string() + " (run `lightlab presets` for the list)");
}

}  // namespace lightlab
