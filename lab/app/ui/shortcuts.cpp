// Keyboard shortcuts (for live lectures: one key per preset; arrows step presets in presentation
// mode and steps otherwise). Ignored while a text field has the keyboard.
#include <SFML/Window/Keyboard.hpp>

#include "app/state/preset_keys.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/student_panel.hpp"

namespace lightlab::lab::ui {

namespace {
bool pressed(sf::Keyboard::Key key) { return ImGui::IsKeyPressed(int(key), false); }
bool pressedRepeat(sf::Keyboard::Key key) { return ImGui::IsKeyPressed(int(key), true); }
}  // namespace

void handleShortcuts(AppContext& ctx) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    LabState& st = ctx.state;
    using K = sf::Keyboard;
    // Presets: 1..9, 0; Shift+1.. for the eleventh and later (preset_keys.hpp).
    for (int d = 0; d <= 9; ++d) {
        if (!pressed(K::Key(K::Num0 + d))) continue;
        if (const int index = presetIndexForKey(d, io.KeyShift); index >= 0) openPresetAt(ctx, index);
    }
    if (io.KeyCtrl && pressed(K::O)) ctx.openFileDialog = true;
    if (io.KeyCtrl && pressed(K::S)) ctx.saveFileDialog = true;
    if (io.KeyCtrl && pressed(K::Q)) ctx.requestQuit = true;
    if (io.KeyCtrl) return;
    if (pressed(K::P) || pressed(K::F11)) {
        st.presentation = !st.presentation;
        if (!st.presentation && ctx.mainView == MainView::TermTable) ctx.mainView = MainView::Scene3D;
        if (st.presentation && st.presetName == "phong-table") ctx.mainView = MainView::TermTable;
    }
    if (pressed(K::Escape) && st.presentation) st.presentation = false;
    if (pressed(K::F1)) ctx.showHelp = !ctx.showHelp;
    if (pressed(K::F)) {
        st.falseColour = !st.falseColour;
        st.revisions.lightingChanged();
    }
    if (pressed(K::A)) st.showArrows = !st.showArrows;
    if (pressed(K::S)) setStudentMode(ctx, !ctx.student.on());
    if (pressed(K::L)) ctx.tr.setLang(ctx.tr.lang() == Lang::En ? Lang::De : Lang::En);
    if (pressed(K::V)) ctx.mainView = MainView::Scene3D;
    if (pressed(K::T)) ctx.mainView = ctx.mainView == MainView::TermTable ? MainView::Scene3D : MainView::TermTable;
    if (pressed(K::C)) ctx.mainView = ctx.mainView == MainView::Compare ? MainView::Scene3D : MainView::Compare;
    if (pressed(K::PageDown)) stepPreset(ctx, +1);
    if (pressed(K::PageUp)) stepPreset(ctx, -1);
    if (pressedRepeat(K::Down)) stepVariant(ctx, +1);
    if (pressedRepeat(K::Up)) stepVariant(ctx, -1);
    if (st.presentation) {
        if (pressed(K::Right) || pressed(K::Space)) stepPreset(ctx, +1);
        if (pressed(K::Left) || pressed(K::BackSpace)) stepPreset(ctx, -1);
        // The arrows belong to the presets here; N / B walk through the pinned pixel's steps.
        if (pressedRepeat(K::N)) ++st.step;
        if (pressedRepeat(K::B) && st.step > 0) --st.step;
    } else {
        if (pressedRepeat(K::Right)) ++st.step;  // clamped where the steps are known
        if (pressedRepeat(K::Left) && st.step > 0) --st.step;
    }
}

}  // namespace lightlab::lab::ui
