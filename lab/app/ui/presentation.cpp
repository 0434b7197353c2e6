// Presentation mode: the main view fills the window below the preset's card (preset_card.cpp: the
// title, the description and the key hints); the formula of the hovered or pinned pixel in large
// type along the bottom, in the room the big area keeps free for it (presentationFormulaHeight).
#include <imgui_internal.h>

#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

void drawPresentationOverlay(const LabState& st, const ViewState& view, const Services& ctx) {
    if (view.mainView != MainView::Scene3D) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const Pin* pin = inspectedPin(st, view);
    std::optional<ShadeResult> result = pin ? inspectPin(st.scene, *pin) : std::nullopt;
    // In a window so it can use the layout code of the inspector; it grows upward from the bottom
    // edge, up to 45 % of the window, and the view above makes room for it.
    ImGui::SetNextWindowPos(ImVec2(10, display.y - 10), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::SetNextWindowBgAlpha(0.72f);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x - 20, display.y * 0.45f));
    // Its own padding: it is begun inside the big area, whose window has none.
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 8));
    ImGui::Begin("##presentation_formula", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs);
    ImGui::PopStyleVar();
    // A formula too long for the zoomed type at this size (many lights, small display) is shown in
    // the normal type instead of being cut off. The window knows from the last frame how tall the
    // zoomed formula got; the choice holds while the formula and the display stay the same.
    static std::string shownKey;
    static bool zoomed = true;
    const std::string key =
        (result
             ? buildFormula(st.scene, st.scene.objects[std::size_t(pin->hit.object)].material, *result, ctx.tr).text()
             : symbolicFormula(st.scene.model).text()) +
        std::to_string(display.x) + "x" + std::to_string(display.y);
    if (key != shownKey) {
        shownKey = key;
        zoomed = true;
    } else if (const ImGuiWindow* last = ImGui::FindWindowByName("##presentation_formula");
               zoomed && last && last->ContentSizeIdeal.y > display.y * 0.45f - 16) {
        zoomed = false;
    }
    if (result) {
        const auto steps = currentSteps(st, view, ctx.tr);
        const Step* step = inspectingHover(st, view) ? nullptr : currentStep(st, steps);
        const Formula f =
            buildFormula(st.scene, st.scene.objects[std::size_t(pin->hit.object)].material, *result, ctx.tr);
        drawFormula(ctx, f, step, zoomed);
        if (step) {
            ImGui::PushFont(zoomed ? ctx.fonts.medium : ctx.fonts.normal);
            ImGui::PushTextWrapPos(display.x - 40);
            ImGui::TextUnformatted(step->sentence.c_str());
            ImGui::PopTextWrapPos();
            ImGui::PopFont();
        }
    } else {
        ImGui::PushFont(zoomed ? ctx.fonts.largeMono : ctx.fonts.mono);
        ImGui::PushTextWrapPos(display.x - 40);
        ImGui::TextUnformatted(symbolicFormula(st.scene.model).text().c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopFont();
    }
    ImGui::End();
}

}  // namespace lightlab::lab::ui
