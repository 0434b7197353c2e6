// Presentation mode: the main view fills the window; large title and description of the preset; the
// formula of the hovered or pinned pixel in large type at the bottom; key hints.
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

void drawPresentationOverlay(AppContext& ctx) {
    const LabState& st = ctx.state;
    const std::string lang(langCode(ctx.tr.lang()));
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImVec2 display = ImGui::GetIO().DisplaySize;

    // Title and description, top left.
    ImGui::PushFont(ctx.fonts.large);
    const int index = currentPresetIndex(ctx);
    std::string title = st.scene.title.get(lang);
    if (index >= 0) title = std::to_string(index + 1) + "/" + std::to_string(ctx.presets.size()) + "  " + title;
    if (st.variant >= 0) title += "  —  " + st.loaded.variants[std::size_t(st.variant)].label.get(lang);
    drawLabel(dl, ImVec2(20, 14), IM_COL32(255, 235, 170, 255), title);
    ImGui::PopFont();
    const std::string description = st.scene.description.get(lang);
    if (!description.empty()) {
        ImGui::PushFont(ctx.fonts.medium);
        const float wrap = display.x * 0.55f;
        const ImVec2 size = ImGui::CalcTextSize(description.c_str(), nullptr, false, wrap);
        dl->AddRectFilled(ImVec2(14, 56), ImVec2(26 + size.x, 62 + size.y), IM_COL32(0, 0, 0, 150), 4);
        dl->AddText(ctx.fonts.medium, ctx.fonts.medium->FontSize, ImVec2(20, 59), IM_COL32(235, 235, 235, 255),
                    description.c_str(), nullptr, wrap);
        ImGui::PopFont();
    }

    // The formula, bottom, in a window so it can use the layout code of the inspector.
    const Pin* pin = ctx.inspected();
    std::optional<ShadeResult> result = pin ? inspectPin(st.scene, *pin) : std::nullopt;
    if (ctx.mainView == MainView::Scene3D) {
        ImGui::SetNextWindowPos(ImVec2(10, display.y - 10), ImGuiCond_Always, ImVec2(0, 1));
        ImGui::SetNextWindowBgAlpha(0.72f);
        ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x - 20, display.y * 0.45f));
        ImGui::Begin("##presentation_formula", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                         ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs);
        if (result) {
            const auto steps = currentSteps(ctx);
            const Step* step = ctx.inspectingHover() ? nullptr : currentStep(ctx, steps);
            const Formula f =
                buildFormula(st.scene, st.scene.objects[std::size_t(pin->hit.object)].material, *result, ctx.tr);
            drawFormula(ctx, f, step, true);
            if (step) {
                ImGui::PushFont(ctx.fonts.large);
                ImGui::PushTextWrapPos(display.x * 0.9f);
                ImGui::TextUnformatted(step->sentence.c_str());
                ImGui::PopTextWrapPos();
                ImGui::PopFont();
            }
        } else {
            ImGui::PushFont(ctx.fonts.largeMono);
            ImGui::TextUnformatted(symbolicFormula(st.scene.model).text().c_str());
            ImGui::PopFont();
        }
        ImGui::End();
    }

    // Keys, top right (the formula runs along the bottom).
    const char* hint = ctx.tr("presentation.keys");
    const ImVec2 size = ImGui::CalcTextSize(hint);
    drawLabel(dl, ImVec2(display.x - size.x - 16, 12), IM_COL32(200, 200, 200, 255), hint);
}

}  // namespace lightlab::lab::ui
