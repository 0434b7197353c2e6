#include "app/script/script.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "lightlab/errors.hpp"

namespace lightlab::lab {

const std::vector<std::pair<std::string, std::string>>& scriptActions() {
    static const std::vector<std::pair<std::string, std::string>> actions = {
        {"set_preset", "name"},
        {"load_scene", "path"},
        {"save_scene", "path"},
        {"set_variant", "name (or null for the base scene)"},
        {"set_lang", "lang: en|de"},
        {"set_model", "model: lambert|phong|blinn-phong"},
        {"set_display", "display: clamp|preserve-hue"},
        {"set_viewer", "viewer: local|infinite"},
        {"false_colour", "on: true|false"},
        {"presentation", "on: true|false"},
        {"main_view", "view: 3d|table|compare|student-difference"},
        {"tab",
         "name: steps|values|pins|editor (inspector) or terms|table|compare|light|spectrum (images); student, "
         "difference in "
         "student mode"},
        {"compare", "a, b: variant names (or null for the edited scene)"},
        {"pin", "x, y (scene pixels), add: bool"},
        {"clear_pins", ""},
        {"select_pin", "index (0-based)"},
        {"step", "n (may be negative)"},
        {"step_to", "index (0-based)"},
        {"select_light", "light (name or index)"},
        {"add_light", "type: point|directional|spot|goniometric|area"},
        {"remove_light", "light (name or index)"},
        {"drag_light", "light, and to_pixel [x, y] or position [x, y, z] or by [dx, dy, dz]"},
        {"orbit", "yaw, pitch (degrees)"},
        {"zoom", "factor"},
        {"hover", "x, y (scene pixels): moves the mouse there"},
        {"click", "x, y (window pixels), shift: bool"},
        {"click_pixel", "x, y (scene pixels): clicks the 3D view there"},
        {"drag_gizmo", "light, to_pixel [x, y] (scene pixels), frames: the mouse drags the light's gizmo"},
        {"drag", "from [x, y], to [x, y] (window pixels), frames: a mouse drag anywhere"},
        {"cross_plane", "plane: n-l|n-e (the cross-section's plane)"},
        {"photometry", "light, plane_deg, solid_in_view, interpolation, orbit [yaw, pitch]: the Light tab"},
        {"views",
         "vector_field, field_grid [c, r], field_r, arrow_scale, inset, inset_orbit [yaw, pitch], "
         "lobe_comparison, difference: auto|displayed|linear"},
        {"global", "on: bool, passes, pixel_samples: beyond the local model (docs/lab.md#beyond-the-local-model)"},
        {"drag_pixel", "from [x, y], to [x, y] (scene pixels), frames: a mouse drag over the 3D view (orbits)"},
        {"key", "key: Left|Right|Up|Down|PageUp|PageDown|Space|Escape|F1|F11|A-Z|0-9, shift: bool"},
        {"wait_frames", "n"},
        {"reset_frame_stats", ""},
        {"dump_state", "file"},
        {"screenshot", "file"},
        {"student_mode", "on: true|false, term: ambient|diffuse|specular|total (the heat map's term)"},
        {"quit", ""},
    };
    return actions;
}

std::vector<ScriptAction> parseScript(const std::string& text, const std::string& file) {
    std::vector<ScriptAction> actions;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        const std::string where = "line " + std::to_string(number);
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(line);
        } catch (const nlohmann::json::parse_error& e) {
            throw InputError(file, where, std::string("is not valid JSON (") + e.what() + ")");
        }
        if (!j.is_object() || !j.contains("action") || !j["action"].is_string())
            throw InputError(
                file, where,
                "expected an object with an \"action\" string, e.g. {\"action\": \"pin\", \"x\": 10, \"y\": 20}");
        const std::string name = j["action"].get<std::string>();
        bool known = false;
        std::string list;
        for (const auto& [a, fields] : scriptActions()) {
            known |= a == name;
            list += (list.empty() ? "" : ", ") + a;
        }
        if (!known)
            throw InputError(file, where + ".action", "\"" + name + "\" is not an action, expected one of: " + list);
        if (name == "views") {
            // Each of its keys switches one overlay; a misspelt one would otherwise be ignored silently.
            static const std::vector<std::string> keys = {"vector_field",    "field_grid", "field_r",
                                                          "arrow_scale",     "inset",      "inset_orbit",
                                                          "lobe_comparison", "difference"};
            for (const auto& [key, value] : j.items()) {
                if (key == "action" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
                std::string expected;
                for (const auto& k : keys) expected += (expected.empty() ? "" : ", ") + k;
                throw InputError(file, where + "." + key, "is not a key of \"views\", expected one of: " + expected);
            }
        }
        actions.push_back({number, name, j});
    }
    return actions;
}

std::vector<ScriptAction> loadScript(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "", "cannot be read (does the script file exist?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseScript(buffer.str(), path);
}

}  // namespace lightlab::lab
