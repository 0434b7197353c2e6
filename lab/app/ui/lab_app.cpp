// The interactive lab (docs/lab.md): `lightlab` without a subcommand. Parses the lab's options and the
// script (both checked before a window opens, so a typo fails fast with a clear message), then runs
// the window (lab_window.cpp).
#include "app/lab_app.hpp"

#include "app/script/script.hpp"
#include "app/state/lab_options.hpp"
#include "app/ui/lab_window.hpp"
#include "lightlab/presets.hpp"
#include "lightlab/scene_io.hpp"

namespace lightlab::lab {

int runLab(const std::vector<std::string>& args) {
    const LabOptions options = parseLabOptions(args);  // a usage error: exit 2 (main.cpp)
    // The scene asked for is read before a window opens: a bad one is bad input, exit 1, and no
    // screenshot is written of a scene nobody asked for.
    if (!options.sceneFile.empty())
        loadScene(options.sceneFile);
    else if (!options.preset.empty())
        loadScene(presetPath(options.preset));
    std::vector<ScriptAction> script;
    if (!options.script.empty()) script = loadScript(options.script);
    return runLabWindow(options, std::move(script));
}

}  // namespace lightlab::lab
