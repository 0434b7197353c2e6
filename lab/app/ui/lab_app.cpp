// The interactive lab (docs/lab.md): `lightlab` without a subcommand. Parses the lab's options and the
// script (both checked before a window opens, so a typo fails fast with a clear message), then runs
// the window (lab_window.cpp).
#include "app/lab_app.hpp"

#include "app/state/lab_options.hpp"
#include "app/ui/lab_window.hpp"
#include "app/script/script.hpp"

namespace lightlab::lab {

int runLab(const std::vector<std::string>& args) {
    const LabOptions options = parseLabOptions(args);  // InputError -> `error: ...`, exit 1 (main.cpp)
    std::vector<ScriptAction> script;
    if (!options.script.empty()) script = loadScript(options.script);
    return runLabWindow(options, std::move(script));
}

}  // namespace lightlab::lab
