#include "app/ui/script_runner.hpp"

#include <cmath>
#include <iostream>
#include <map>

#include "app/state/scene_edits.hpp"
#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/state_dump.hpp"
#include "app/ui/student_panel.hpp"
#include "app/ui/views_dump.hpp"
#include "app/views/view_camera.hpp"

namespace lightlab::lab {

namespace {
using Json = nlohmann::json;

sf::Event mouseMove(ImVec2 p) {
    sf::Event e;
    e.type = sf::Event::MouseMoved;
    e.mouseMove.x = int(std::lround(p.x));
    e.mouseMove.y = int(std::lround(p.y));
    return e;
}
sf::Event mouseButton(bool down, ImVec2 p) {
    sf::Event e;
    e.type = down ? sf::Event::MouseButtonPressed : sf::Event::MouseButtonReleased;
    e.mouseButton.button = sf::Mouse::Left;
    e.mouseButton.x = int(std::lround(p.x));
    e.mouseButton.y = int(std::lround(p.y));
    return e;
}
sf::Event keyEvent(bool down, sf::Keyboard::Key code, bool shift) {
    sf::Event e;
    e.type = down ? sf::Event::KeyPressed : sf::Event::KeyReleased;
    e.key.code = code;
    e.key.alt = false;
    e.key.control = false;
    e.key.shift = shift;
    e.key.system = false;
    return e;
}

std::optional<sf::Keyboard::Key> keyNamed(const std::string& name) {
    using K = sf::Keyboard;
    static const std::map<std::string, K::Key> named = {
        {"Left", K::Left},   {"Right", K::Right},   {"Up", K::Up},
        {"Down", K::Down},   {"PageUp", K::PageUp}, {"PageDown", K::PageDown},
        {"Space", K::Space}, {"Escape", K::Escape}, {"Backspace", K::BackSpace},
        {"F1", K::F1},       {"F11", K::F11},       {"Enter", K::Return}};
    if (auto it = named.find(name); it != named.end()) return it->second;
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return K::Key(K::A + (name[0] - 'A'));
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return K::Key(K::A + (name[0] - 'a'));
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return K::Key(K::Num0 + (name[0] - '0'));
    return std::nullopt;
}

double number(const Json& args, const char* key) {
    if (!args.contains(key) || !args[key].is_number())
        throw std::invalid_argument(std::string("needs a number \"") + key + "\"");
    return args[key].get<double>();
}
std::string text(const Json& args, const char* key) {
    if (!args.contains(key) || !args[key].is_string())
        throw std::invalid_argument(std::string("needs a string \"") + key + "\"");
    return args[key].get<std::string>();
}
Vec3 triple(const Json& args, const char* key) {
    const Json& v = args.at(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
        throw std::invalid_argument(std::string("\"") + key + "\" must be [x, y, z]");
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}
std::pair<double, double> pair2(const Json& args, const char* key) {
    const Json& v = args.at(key);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        throw std::invalid_argument(std::string("\"") + key + "\" must be [x, y]");
    return {v[0].get<double>(), v[1].get<double>()};
}

int lightIndex(const Scene& scene, const Json& args) {
    if (!args.contains("light")) throw std::invalid_argument("needs \"light\" (a name or an index)");
    const Json& l = args["light"];
    if (l.is_number_integer()) {
        const int i = l.get<int>();
        if (i < 0 || i >= int(scene.lights.size()))
            throw std::invalid_argument("light index " + std::to_string(i) + " is out of range");
        return i;
    }
    if (l.is_string())
        for (int i = 0; i < int(scene.lights.size()); ++i)
            if (scene.lights[std::size_t(i)].name == l.get<std::string>()) return i;
    throw std::invalid_argument("no light " + l.dump() + " in this scene");
}

int variantIndex(const LabState& st, const Json& v) {
    if (v.is_null()) return -1;
    if (v.is_string())
        for (int k = 0; k < int(st.loaded.variants.size()); ++k)
            if (st.loaded.variants[std::size_t(k)].name == v.get<std::string>()) return k;
    throw std::invalid_argument("no variant " + v.dump() + " in this scene");
}

/// The side tab or the bottom tab named `t` is selected on the next frame.
void selectTab(AppContext& ctx, const std::string& t) {
    static const std::map<std::string, SideTab> side = {{"steps", SideTab::Steps},
                                                        {"values", SideTab::Values},
                                                        {"pins", SideTab::Pins},
                                                        {"editor", SideTab::Editor},
                                                        {"student", SideTab::Student}};
    static const std::map<std::string, BottomTab> bottom = {
        {"terms", BottomTab::Terms}, {"table", BottomTab::Table},       {"compare", BottomTab::Compare},
        {"light", BottomTab::Light}, {"spectrum", BottomTab::Spectrum}, {"difference", BottomTab::StudentDifference}};
    if (auto it = side.find(t); it != side.end()) {
        ctx.sideTab = it->second;
        ctx.sideTabForced = true;
    } else if (auto b = bottom.find(t); b != bottom.end()) {
        ctx.bottomTab = b->second;
        ctx.bottomTabForced = true;
    } else {
        throw std::invalid_argument(
            "\"name\" must be steps, values, pins, editor, student, terms, table, compare, light, spectrum or "
            "difference");
    }
}

}  // namespace

ScriptRunner::ScriptRunner(std::vector<ScriptAction> actions, std::string file,
                           std::function<bool(const std::string&)> capture)
    : actions_(std::move(actions)), file_(std::move(file)), capture_(std::move(capture)) {}

void ScriptRunner::fail(AppContext& ctx, const ScriptAction& a, const std::string& problem) {
    ++failures_;
    const std::string message = file_ + ": line " + std::to_string(a.line) + " (" + a.action + "): " + problem;
    std::cerr << "script error: " << message << "\n";
    ctx.scriptMessage = message;
    ctx.state.error = message;
}

void ScriptRunner::queueClick(ImVec2 at, bool shift) {
    pending_.push_back([at, shift](AppContext&, FramePlan& plan) {
        if (shift) plan.events.push_back(keyEvent(true, sf::Keyboard::LShift, true));
        plan.events.push_back(mouseMove(at));
    });
    pending_.push_back([at](AppContext&, FramePlan& plan) { plan.events.push_back(mouseButton(true, at)); });
    pending_.push_back([at, shift](AppContext&, FramePlan& plan) {
        plan.events.push_back(mouseButton(false, at));
        if (shift) plan.events.push_back(keyEvent(false, sf::Keyboard::LShift, false));
    });
}

void ScriptRunner::queueDrag(ImVec2 start, ImVec2 to, int frames) {
    pending_.push_back([start](AppContext&, FramePlan& p) { p.events.push_back(mouseMove(start)); });
    pending_.push_back([start](AppContext&, FramePlan& p) { p.events.push_back(mouseButton(true, start)); });
    for (int k = 1; k <= frames; ++k) {
        const float t = float(k) / float(frames);
        const ImVec2 at(start.x + (to.x - start.x) * t, start.y + (to.y - start.y) * t);
        pending_.push_back([at](AppContext&, FramePlan& p) { p.events.push_back(mouseMove(at)); });
    }
    pending_.push_back([to](AppContext&, FramePlan& p) { p.events.push_back(mouseButton(false, to)); });
}

void ScriptRunner::beginFrame(AppContext& ctx, FramePlan& plan) {
    if (wait_ > 0) {
        --wait_;
        return;
    }
    if (!pending_.empty()) {
        MicroStep step = std::move(pending_.front());
        pending_.pop_front();
        step(ctx, plan);
        return;
    }
    if (next_ < actions_.size()) {
        const ScriptAction& a = actions_[next_++];
        try {
            run(a, ctx, plan);
        } catch (const std::exception& e) {
            fail(ctx, a, e.what());
        }
    }
}

void ScriptRunner::run(const ScriptAction& a, AppContext& ctx, FramePlan& plan) {
    // One family of actions per function; the parser (script.cpp) has checked that the name is known.
    using Family = bool (ScriptRunner::*)(const ScriptAction&, AppContext&, FramePlan&);
    static constexpr Family families[] = {&ScriptRunner::runDocumentAction,   &ScriptRunner::runViewAction,
                                          &ScriptRunner::runInspectionAction, &ScriptRunner::runEditAction,
                                          &ScriptRunner::runInputAction,      &ScriptRunner::runControlAction};
    for (Family family : families)
        if ((this->*family)(a, ctx, plan)) return;
}

// The scene: presets, files, variants, language, model, display, viewer.
bool ScriptRunner::runDocumentAction(const ScriptAction& a, AppContext& ctx, FramePlan&) {
    LabState& st = ctx.state;
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "set_preset") {
        if (!openPresetNamed(ctx, text(j, "name"))) fail(ctx, a, st.error);
    } else if (name == "load_scene") {
        openFile(ctx, text(j, "path"));  // a bad file shows its message; not a script error
    } else if (name == "save_scene") {
        if (!saveSceneFile(st, text(j, "path"))) fail(ctx, a, st.error);
    } else if (name == "set_variant") {
        selectVariant(st, variantIndex(st, j.value("name", Json())));
    } else if (name == "set_lang") {
        const auto lang = parseLang(text(j, "lang"));
        if (!lang) throw std::invalid_argument("\"lang\" must be \"en\" or \"de\"");
        ctx.tr.setLang(*lang);
    } else if (name == "set_model") {
        const auto m = parseLightingModel(text(j, "model"));
        if (!m) throw std::invalid_argument("\"model\" must be lambert, phong or blinn-phong");
        st.scene.model = *m;
        st.revisions.lightingChanged();
    } else if (name == "set_display") {
        const auto d = parseDisplayMode(text(j, "display"));
        if (!d) throw std::invalid_argument("\"display\" must be clamp or preserve-hue");
        st.scene.display = *d;
        st.revisions.lightingChanged();
    } else if (name == "set_viewer") {
        const auto v = parseViewerMode(text(j, "viewer"));
        if (!v) throw std::invalid_argument("\"viewer\" must be local or infinite");
        st.scene.camera.viewer = *v;
        st.revisions.lightingChanged();
    } else {
        return false;
    }
    return true;
}

// What is shown: false colour, presentation mode, the main view, tabs, the comparison, the cross-section's plane.
bool ScriptRunner::runViewAction(const ScriptAction& a, AppContext& ctx, FramePlan&) {
    LabState& st = ctx.state;
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "false_colour") {
        st.falseColour = j.value("on", true);
        st.revisions.lightingChanged();
    } else if (name == "presentation") {
        st.presentation = j.value("on", true);
        if (st.presentation && st.presetName == "phong-table") ctx.mainView = MainView::TermTable;
        if (!st.presentation && ctx.mainView == MainView::TermTable) ctx.mainView = MainView::Scene3D;
    } else if (name == "main_view") {
        const std::string v = text(j, "view");
        if (v == "3d")
            ctx.mainView = MainView::Scene3D;
        else if (v == "table")
            ctx.mainView = MainView::TermTable;
        else if (v == "compare")
            ctx.mainView = MainView::Compare;
        else if (v == "student-difference")
            ctx.mainView = MainView::StudentDifference;
        else
            throw std::invalid_argument("\"view\" must be 3d, table, compare or student-difference");
    } else if (name == "tab") {
        selectTab(ctx, text(j, "name"));
    } else if (name == "compare") {
        if (j.contains("a")) st.compare.a = variantIndex(st, j["a"]);
        if (j.contains("b")) st.compare.b = variantIndex(st, j["b"]);
        if (j.contains("gain")) st.compare.gain = float(number(j, "gain"));
        ctx.bottomTab = BottomTab::Compare;
        ctx.bottomTabForced = true;
    } else if (name == "views") {
        viewsAction(ctx, j);
    } else if (name == "cross_plane") {
        const std::string plane = text(j, "plane");
        if (plane == "n-l")
            st.plane = CrossSectionPlane::NormalLight;
        else if (plane == "n-e")
            st.plane = CrossSectionPlane::NormalEye;
        else
            throw std::invalid_argument("\"plane\" must be n-l or n-e");
    } else {
        return false;
    }
    return true;
}

// Pins and the step-through.
bool ScriptRunner::runInspectionAction(const ScriptAction& a, AppContext& ctx, FramePlan&) {
    LabState& st = ctx.state;
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "pin") {
        const int x = int(number(j, "x")), y = int(number(j, "y"));
        if (!pinPixel(st, x, y, j.value("add", false)))
            throw std::invalid_argument("pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                        ") lies outside the " + std::to_string(st.scene.width) + "x" +
                                        std::to_string(st.scene.height) + " image");
        ctx.followMouse = j.value("follow_mouse", ctx.followMouse);
    } else if (name == "clear_pins") {
        st.pins.clear();
        st.selectedPin = -1;
        st.step = 0;
    } else if (name == "select_pin") {
        const int i = int(number(j, "index"));
        if (i < 0 || i >= int(st.pins.size())) throw std::invalid_argument("no pin " + std::to_string(i));
        st.selectedPin = i;
        st.step = 0;
    } else if (name == "step") {
        st.step = std::max(0, st.step + int(j.value("n", 1)));
    } else if (name == "step_to") {
        st.step = std::max(0, int(number(j, "index")));
    } else {
        return false;
    }
    return true;
}

// Scene edits: lights, the camera, the photometry tab.
bool ScriptRunner::runEditAction(const ScriptAction& a, AppContext& ctx, FramePlan&) {
    LabState& st = ctx.state;
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "select_light") {
        st.selectedLight = lightIndex(st.scene, j);
    } else if (name == "add_light") {
        const auto type = parseLightType(text(j, "type"));
        if (!type) throw std::invalid_argument("\"type\" must be point, directional, spot, goniometric or area");
        st.scene.lights.push_back(newLight(*type, st.scene));
        st.selectedLight = int(st.scene.lights.size()) - 1;
        st.revisions.lightingChanged();
    } else if (name == "remove_light") {
        st.scene.lights.erase(st.scene.lights.begin() + lightIndex(st.scene, j));
        st.selectedLight = 0;
        st.step = 0;
        st.revisions.lightingChanged();
    } else if (name == "drag_light") {
        const int i = lightIndex(st.scene, j);
        Light& light = st.scene.lights[std::size_t(i)];
        if (j.contains("to_pixel")) {
            const auto [x, y] = pair2(j, "to_pixel");
            dragLightToPixel(st.scene, i, x + 0.5, y + 0.5, st.scene.width, st.scene.height);
        } else if (j.contains("position")) {
            setLightPositionOrDirection(light, triple(j, "position"));
        } else if (j.contains("by")) {
            setLightPositionOrDirection(light, lightPositionOrDirection(light) + triple(j, "by"));
        } else {
            throw std::invalid_argument("needs \"to_pixel\", \"position\" or \"by\"");
        }
        st.selectedLight = i;
        st.revisions.lightingChanged();
    } else if (name == "orbit") {
        orbitCamera(st.scene.camera, j.value("yaw", 0.0), j.value("pitch", 0.0));
        st.revisions.geometryChanged();
    } else if (name == "zoom") {
        zoomCamera(st.scene.camera, number(j, "factor"));
        st.revisions.geometryChanged();
    } else if (name == "photometry") {
        photometryAction(ctx, j);
    } else if (name == "global") {
        ui::globalAction(ctx, j);
    } else {
        return false;
    }
    return true;
}

// Mouse and keys, as SFML events through the input adapter.
bool ScriptRunner::runInputAction(const ScriptAction& a, AppContext& ctx, FramePlan& plan) {
    LabState& st = ctx.state;
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "hover") {
        if (!ctx.view.valid()) throw std::invalid_argument("the 3D view is not shown");
        plan.events.push_back(
            mouseMove(ui::screenOfScenePixel(st.scene, ctx.view.image, number(j, "x"), number(j, "y"))));
    } else if (name == "click") {
        queueClick(ImVec2(float(number(j, "x")), float(number(j, "y"))), j.value("shift", false));
    } else if (name == "click_pixel") {
        if (!ctx.view.valid()) throw std::invalid_argument("the 3D view is not shown");
        queueClick(ui::screenOfScenePixel(st.scene, ctx.view.image, number(j, "x"), number(j, "y")),
                   j.value("shift", false));
    } else if (name == "drag_gizmo") {
        if (!ctx.view.valid()) throw std::invalid_argument("the 3D view is not shown");
        const int i = lightIndex(st.scene, j);
        const auto gizmo = ui::gizmoOnScreen(ctx, i);
        if (!gizmo) throw std::invalid_argument("the light's gizmo is behind the camera");
        const std::optional<ImVec2> from = gizmo->at;
        const auto [tx, ty] = pair2(j, "to_pixel");
        queueDrag(*from, ui::screenOfScenePixel(st.scene, ctx.view.image, tx, ty),
                  std::max(1, int(j.value("frames", 10))));
    } else if (name == "drag") {
        const auto [fx, fy] = pair2(j, "from");
        const auto [tx, ty] = pair2(j, "to");
        queueDrag(ImVec2(float(fx), float(fy)), ImVec2(float(tx), float(ty)), std::max(1, int(j.value("frames", 10))));
    } else if (name == "drag_pixel") {
        if (!ctx.view.valid()) throw std::invalid_argument("the 3D view is not shown");
        const auto [fx, fy] = pair2(j, "from");
        const auto [tx, ty] = pair2(j, "to");
        queueDrag(ui::screenOfScenePixel(st.scene, ctx.view.image, fx, fy),
                  ui::screenOfScenePixel(st.scene, ctx.view.image, tx, ty), std::max(1, int(j.value("frames", 10))));
    } else if (name == "key") {
        const auto key = keyNamed(text(j, "key"));
        if (!key) throw std::invalid_argument("unknown key \"" + text(j, "key") + "\"");
        const bool shift = j.value("shift", false);
        if (shift) plan.events.push_back(keyEvent(true, sf::Keyboard::LShift, true));
        plan.events.push_back(keyEvent(true, *key, shift));
        plan.events.push_back(keyEvent(false, *key, shift));
        if (shift) plan.events.push_back(keyEvent(false, sf::Keyboard::LShift, false));
        // ImGui 1.86 sees a key pressed again only after a frame with it up.
        pending_.push_back([](AppContext&, FramePlan&) {});
    } else {
        return false;
    }
    return true;
}

// The run itself: waiting, frame statistics, dumps and screenshots, student mode, quitting.
bool ScriptRunner::runControlAction(const ScriptAction& a, AppContext& ctx, FramePlan& plan) {
    const Json& j = a.args;
    const std::string& name = a.action;
    if (name == "wait_frames") {
        wait_ = std::max(0, int(number(j, "n")));
    } else if (name == "reset_frame_stats") {
        ctx.frames.reset();
    } else if (name == "dump_state") {
        const std::string file = text(j, "file");
        plan.complete = true;
        plan.afterRender.push_back([this, &ctx, file, a] {
            try {
                writeStateDump(ctx, file);
            } catch (const std::exception& e) {
                fail(ctx, a, e.what());
            }
        });
    } else if (name == "screenshot") {
        const std::string file = text(j, "file");
        plan.complete = true;
        plan.afterRender.push_back([this, &ctx, file, a] {
            if (!capture_(file)) fail(ctx, a, "cannot write " + file);
        });
    } else if (name == "student_mode") {
        if (!ui::setStudentMode(ctx, j.value("on", true)))
            throw std::invalid_argument("this lightlab has no student library");
        if (j.contains("term")) {
            const auto term = parseTerm(text(j, "term"));
            if (!term) throw std::invalid_argument("\"term\" must be ambient, diffuse, specular or total");
            ctx.student.heatTerm = *term;
        }
    } else if (name == "quit") {
        ctx.requestQuit = true;
    } else {
        return false;
    }
    return true;
}

}  // namespace lightlab::lab
