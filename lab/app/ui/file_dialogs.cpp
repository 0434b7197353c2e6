// Open / Save as: a path field and the preset files as a list to pick from. A file that does not
// load shows core's message in the banner and the current scene stays.
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/state/scene_session.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"

namespace lightlab::lab::ui {

void drawFileDialogs(AppContext& ctx) {
    if (ctx.openFileDialog) {
        ImGui::OpenPopup("###open");
        ctx.openFileDialog = false;
        if (ctx.filePath.empty()) ctx.filePath = ctx.state.scenePath;
    }
    if (ctx.saveFileDialog) {
        ImGui::OpenPopup("###save");
        ctx.saveFileDialog = false;
        if (ctx.filePath.empty()) ctx.filePath = "scene.json";
    }
    const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.4f);
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal((std::string(ctx.tr("dialog.open")) + "###open").c_str(), nullptr,
                               ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##path", &ctx.filePath, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::TextDisabled("%s", ctx.tr("dialog.presets_folder"));
        ImGui::BeginChild("##files", ImVec2(0, 200), true);
        for (const auto& p : ctx.presets)
            if (ImGui::Selectable(std::filesystem::path(p.path).filename().string().c_str(), p.path == ctx.filePath))
                ctx.filePath = p.path;
        ImGui::EndChild();
        if (ImGui::Button(ctx.tr("dialog.load")) || enter) {
            openFile(ctx, ctx.filePath);
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button(ctx.tr("dialog.cancel"))) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal((std::string(ctx.tr("dialog.save")) + "###save").c_str(), nullptr,
                               ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##path", &ctx.filePath, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::TextWrapped("%s", ctx.tr("editor.save_tip"));
        if (ImGui::Button(ctx.tr("dialog.save_button")) || enter) {
            saveSceneFile(ctx.state, ctx.filePath);
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button(ctx.tr("dialog.cancel"))) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

}  // namespace lightlab::lab::ui
