#pragma once
/// \file script.hpp
/// `lightlab --script FILE`: a recorded sequence of UI actions, one JSON object per line (docs/lab.md
/// lists every action and its fields). Blank lines and lines starting with # are ignored. The whole
/// file is checked before the window opens: an unknown action or a line that is not a JSON object is
/// an InputError naming the file and the line.
///
///   {"action": "set_preset", "name": "phong-table"}
///   {"action": "pin", "x": 200, "y": 180}
///   {"action": "step", "n": 3}
///   {"action": "dump_state", "file": "state.json"}
///   {"action": "quit"}
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lightlab::lab {

struct ScriptAction {
    int line = 0;
    std::string action;
    nlohmann::json args;  ///< the whole object (including "action")
};

/// Every action the runner knows, with the fields it takes (for messages and docs).
const std::vector<std::pair<std::string, std::string>>& scriptActions();

/// Parse a script's text; throws InputError(file, "line N", problem).
std::vector<ScriptAction> parseScript(const std::string& text, const std::string& file);
/// Read and parse a script file; a missing file is an InputError.
std::vector<ScriptAction> loadScript(const std::string& path);

}  // namespace lightlab::lab
