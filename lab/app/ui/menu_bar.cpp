// The menu bar: File, Presets (also as one-click numbered buttons), View, Language, Help; on the
// right the frame time, the render resolution and which core path shades the images.
#include <cstdio>

#include "app/state/preset_keys.hpp"
#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/student_panel.hpp"
#include "app/views/progressive_image.hpp"

namespace lightlab::lab::ui {

namespace {
/// `text` shortened at a character boundary and ended with "…" to fit `width` (empty when not even
/// that fits).
std::string elideToWidth(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    const char* ellipsis = "…";
    for (std::size_t n = text.size(); n > 0; --n) {
        if ((static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) continue;  // inside a UTF-8 sequence
        const std::string shorter = text.substr(0, n) + ellipsis;
        if (ImGui::CalcTextSize(shorter.c_str()).x <= width) return n >= 4 ? shorter : std::string();
    }
    return {};
}

void presetMenu(AppContext& ctx) {
    const std::string lang(langCode(ctx.tr.lang()));
    for (int i = 0; i < int(ctx.presets.size()); ++i) {
        const PresetInfo& p = ctx.presets[std::size_t(i)];
        if (ImGui::MenuItem(p.title.get(lang).c_str(), presetKeyName(i, ctx.tr).c_str(),
                            p.name == ctx.state.presetName))
            openPresetAt(ctx, i);
        if (ImGui::IsItemHovered() && !p.description.get(lang).empty()) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
            ImGui::TextUnformatted(p.description.get(lang).c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
    }
    if (ctx.presets.empty()) ImGui::TextDisabled("%s", ctx.tr("menu.no_presets"));
}
}  // namespace

void drawMenuBar(AppContext& ctx) {
    LabState& st = ctx.state;
    const auto& tr = ctx.tr;
    if (!ImGui::BeginMainMenuBar()) return;
    ctx.layout.menuHeight = ImGui::GetWindowSize().y;
    if (ImGui::BeginMenu((std::string(tr("menu.file")) + "###file").c_str())) {
        const std::string ctrl = std::string(tr("key.ctrl")) + "+";  // "Strg" on German keyboards
        if (ImGui::MenuItem(tr("menu.open"), (ctrl + "O").c_str())) ctx.openFileDialog = true;
        if (ImGui::MenuItem(tr("menu.save"), (ctrl + "S").c_str())) ctx.saveFileDialog = true;
        if (ImGui::MenuItem(tr("menu.reset_scene"))) selectVariant(st, st.variant);
        if (ImGui::MenuItem(tr("menu.reset_camera"))) resetCamera(st);
        ImGui::Separator();
        if (ImGui::MenuItem(tr("menu.quit"), (ctrl + "Q").c_str())) ctx.requestQuit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu((std::string(tr("menu.presets")) + "###presets").c_str())) {
        presetMenu(ctx);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu((std::string(tr("menu.view")) + "###view").c_str())) {
        if (ImGui::MenuItem(tr("menu.presentation"), "P / F11", st.presentation)) st.presentation = !st.presentation;
        if (ImGui::MenuItem(tr("menu.false_colour"), "F", st.falseColour)) {
            st.falseColour = !st.falseColour;
            st.revisions.lightingChanged();
        }
        if (ImGui::MenuItem(tr("menu.arrows"), "A", st.showArrows)) st.showArrows = !st.showArrows;
        ImGui::Separator();
        if (ImGui::MenuItem(tr("menu.main_3d"), "V", ctx.mainView == MainView::Scene3D))
            ctx.mainView = MainView::Scene3D;
        if (ImGui::MenuItem(tr("menu.main_table"), "T", ctx.mainView == MainView::TermTable))
            ctx.mainView = MainView::TermTable;
        if (ImGui::MenuItem(tr("menu.main_compare"), "C", ctx.mainView == MainView::Compare))
            ctx.mainView = MainView::Compare;
        ImGui::Separator();
        drawStudentMenuItems(ctx);
        ImGui::Separator();
        if (!st.loaded.variants.empty()) {
            if (ImGui::MenuItem(tr("menu.next_variant"), tr("key.down"))) stepVariant(ctx, +1);
            if (ImGui::MenuItem(tr("menu.previous_variant"), tr("key.up"))) stepVariant(ctx, -1);
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu((std::string(tr("menu.language")) + "###lang").c_str())) {
        if (ImGui::MenuItem("English", "L", ctx.tr.lang() == Lang::En)) ctx.tr.setLang(Lang::En);
        if (ImGui::MenuItem("Deutsch", "L", ctx.tr.lang() == Lang::De)) ctx.tr.setLang(Lang::De);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu((std::string(tr("menu.help")) + "###help").c_str())) {
        if (ImGui::MenuItem(tr("menu.keys"), "F1")) ctx.showHelp = true;
        ImGui::EndMenu();
    }
    // One click per preset, as many as leave room for the frame time; the rest behind "…".
    ImGui::TextDisabled("|");
    const std::string lang(langCode(ctx.tr.lang()));
    const float padding = 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x;
    const float reserve = ImGui::CalcTextSize("000.0 ms (000 fps)").x + ImGui::CalcTextSize("…").x + 3 * padding + 12;
    int shown = int(ctx.presets.size());
    for (int i = 0; i < int(ctx.presets.size()); ++i) {
        const std::string label = std::to_string(i + 1);
        if (ImGui::GetCursorPosX() + ImGui::CalcTextSize(label.c_str()).x + padding + reserve >
            ImGui::GetWindowWidth()) {
            shown = i;
            break;
        }
        const bool current = ctx.presets[std::size_t(i)].name == st.presetName;
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.75f, 0.55f, 0.10f, 1));
        if (ImGui::SmallButton((label + "##preset").c_str())) openPresetAt(ctx, i);
        if (current) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s  [%s]", ctx.presets[std::size_t(i)].title.get(lang).c_str(),
                              presetKeyName(i, ctx.tr).c_str());
    }
    if (shown < int(ctx.presets.size())) {
        if (ImGui::SmallButton("…##more_presets")) ImGui::OpenPopup("more_presets");
        if (ImGui::BeginPopup("more_presets")) {
            for (int i = shown; i < int(ctx.presets.size()); ++i) {
                const std::string item = std::to_string(i + 1) + "  " + ctx.presets[std::size_t(i)].title.get(lang);
                if (ImGui::Selectable(item.c_str(), ctx.presets[std::size_t(i)].name == st.presetName))
                    openPresetAt(ctx, i);
            }
            ImGui::EndPopup();
        }
    }
    // Frame time, render resolution, core path -- the longest of these that fits in what the menus
    // and buttons leave; the title in the room between, shortened with "…" when it does not fit (the
    // preset card below shows what the preset is about in full).
    const double ms = ctx.frames.medianMs();
    const double fps = ms > 0 ? 1000.0 / ms : 0.0;
    // The 3D view's resolution only while it is shown (else its image is not kept up to date).
    const ManagedImage* main = ctx.mainView == MainView::Scene3D ? ctx.images.find("main") : nullptr;
    const char* impl = toString(ctx.student.on() ? ShadingImpl::Student : preferredShadingImpl()).data();
    char full[200], withImpl[120], timeOnly[60];
    if (main && !main->image.refined())
        std::snprintf(full, sizeof full, "%.1f ms (%.0f fps) · %d×%d · 1/%d · %s", ms, fps, main->image.width(),
                      main->image.height(), main->image.previewScale(), impl);
    else if (main)
        std::snprintf(full, sizeof full, "%.1f ms (%.0f fps) · %d×%d · %s", ms, fps, main->image.width(),
                      main->image.height(), impl);
    else
        std::snprintf(full, sizeof full, "%.1f ms (%.0f fps) · %s", ms, fps, impl);
    std::snprintf(withImpl, sizeof withImpl, "%.1f ms (%.0f fps) · %s", ms, fps, impl);
    std::snprintf(timeOnly, sizeof timeOnly, "%.1f ms (%.0f fps)", ms, fps);
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float room = ImGui::GetWindowWidth() - ImGui::GetCursorPosX() - 12;
    const char* status = timeOnly;
    for (const char* candidate : {full, withImpl})
        if (ImGui::CalcTextSize(candidate).x + 2 * spacing + 60 <= room) {
            status = candidate;
            break;
        }
    const float w = ImGui::CalcTextSize(status).x;
    const float statusX = ImGui::GetWindowWidth() - w - 12;
    const std::string title = elideToWidth(st.scene.title.get(lang), room - w - 2 * spacing);
    if (!title.empty()) ImGui::TextUnformatted(title.c_str());
    ImGui::SetCursorPosX(statusX);  // the menu bar lays its items out on one line
    ImGui::TextUnformatted(status);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("menu.status_tip"));
    ImGui::EndMainMenuBar();
}

void drawHelpWindow(ViewState& view, const Services& ctx) {
    if (!view.showHelp) return;
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin((std::string(ctx.tr("help.title")) + "###help").c_str(), &view.showHelp,
                     ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextUnformatted(format(ctx.tr("help.keys"), {presetKeysHelp(int(ctx.presets.size()), ctx.tr)}).c_str());
        ImGui::Separator();
        ImGui::TextUnformatted(ctx.tr("help.mouse"));
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

}  // namespace lightlab::lab::ui
