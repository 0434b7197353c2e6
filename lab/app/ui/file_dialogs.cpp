// Open / Save as: a path field and the preset files as a list to pick from. A file that does not
// load shows core's message in the banner and the current scene stays.
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/state/scene_session.hpp"
#include "app/ui/panels.hpp"

namespace lightlab::lab::ui {

std::optional<std::string> drawFileDialogs(LabState& st, ViewState& view, const Services& ctx) {
    std::optional<std::string> open;
    if (view.openFileDialog) {
        ImGui::OpenPopup("###open");
        view.openFileDialog = false;
        if (view.filePath.empty()) view.filePath = st.scenePath;
    }
    if (view.saveFileDialog) {
        ImGui::OpenPopup("###save");
        view.saveFileDialog = false;
        if (view.filePath.empty()) view.filePath = "scene.json";
    }
    const ImVec2 center(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.4f);
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal((std::string(ctx.tr("dialog.open")) + "###open").c_str(), nullptr,
                               ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##path", &view.filePath, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::TextDisabled("%s", ctx.tr("dialog.presets_folder"));
        ImGui::BeginChild("##files", ImVec2(0, 200), true);
        for (const auto& p : ctx.presets)
            if (ImGui::Selectable(std::filesystem::path(p.path).filename().string().c_str(), p.path == view.filePath))
                view.filePath = p.path;
        ImGui::EndChild();
        if (ImGui::Button(ctx.tr("dialog.load")) || enter) {
            open = view.filePath;  // the caller opens it (every part of the lab changes)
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
        const bool enter = ImGui::InputText("##path", &view.filePath, ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::TextWrapped("%s", ctx.tr("editor.save_tip"));
        if (ImGui::Button(ctx.tr("dialog.save_button")) || enter) {
            saveSceneFile(st, view.filePath);
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button(ctx.tr("dialog.cancel"))) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return open;
}

}  // namespace lightlab::lab::ui
