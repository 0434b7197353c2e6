#include "app/ui/preset_card.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include "app/ui/preset_actions.hpp"

namespace lightlab::lab::ui {

namespace {
constexpr float kPad = 6;  // around the card's text
const ImVec4 kTitleColour{1.0f, 0.92f, 0.67f, 1}, kDescriptionColour{0.92f, 0.92f, 0.85f, 1},
    kKeysColour{0.62f, 0.62f, 0.62f, 1};

std::string presentationTitle(const LabState& st, const Services& ctx, const std::string& lang) {
    std::string title = st.scene.title.get(lang);
    const int index = presetIndexOf(ctx.presets, st.presetName);
    if (index >= 0) title = std::to_string(index + 1) + "/" + std::to_string(ctx.presets.size()) + "  " + title;
    if (st.variant >= 0) title += "  —  " + st.loaded.variants[std::size_t(st.variant)].label.get(lang);
    return title;
}

/// One wrapped paragraph from the cursor's line, `width` wide, in `font`; returns its height.
float paragraph(ImFont* font, const ImVec4& colour, const std::string& text, ImVec2 at, float width) {
    ImGui::PushFont(font);
    ImGui::SetCursorScreenPos(at);
    const float windowX = ImGui::GetWindowPos().x;
    ImGui::PushTextWrapPos(at.x + width - windowX);
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopStyleColor();
    ImGui::PopTextWrapPos();
    const float height = ImGui::GetItemRectSize().y;
    ImGui::PopFont();
    return height;
}

float textWidth(ImFont* font, const char* text) {
    ImGui::PushFont(font);
    const float w = ImGui::CalcTextSize(text).x;
    ImGui::PopFont();
    return w;
}
}  // namespace

float drawPresetCard(const LabState& st, ViewState& view, const Services& ctx, const Rect& area) {
    const std::string lang(langCode(ctx.tr.lang()));
    const std::string description = st.scene.description.get(lang);
    const float width = area.size.x - 2 * kPad;
    if (width < 40) return 0;
    float y = area.min.y + kPad;
    const float x = area.min.x + kPad;
    if (st.presentation) {
        // The title for the room, the key hints for the presenter: beside the title when both fit,
        // else on their own line below it -- never over it.
        const std::string title = presentationTitle(st, ctx, lang);
        const char* keys = ctx.tr("presentation.keys");
        // The keys zoomed too: the presenter reads them from a step away.
        const float keysWidth = textWidth(ctx.fonts.medium, keys);
        view.overlays.drawing.keysPx = ctx.fonts.medium->FontSize;
        const float titleWidth = textWidth(ctx.fonts.large, title.c_str());
        const bool keysBeside = titleWidth + 24 + keysWidth <= width;
        y += paragraph(ctx.fonts.large, kTitleColour, title, ImVec2(x, y), keysBeside ? width - keysWidth - 24 : width);
        if (keysBeside)
            paragraph(ctx.fonts.medium, kKeysColour, keys, ImVec2(x + width - keysWidth, area.min.y + kPad), keysWidth);
        else
            y += paragraph(ctx.fonts.medium, kKeysColour, keys, ImVec2(x, y + 2), width) + 2;
        if (!description.empty())
            y += 4 + paragraph(ctx.fonts.medium, kDescriptionColour, description, ImVec2(x, y + 4), width);
    } else {
        view.overlays.drawing.keysPx = 0;
        if (description.empty()) return 0;
        y += paragraph(ctx.fonts.normal, kDescriptionColour, description, ImVec2(x, y), width);
    }
    return y + kPad - area.min.y;
}

float presentationFormulaHeight(const LabState& st, const ViewState& view) {
    if (!st.presentation || view.mainView != MainView::Scene3D) return 0;
    const ImGuiWindow* formula = ImGui::FindWindowByName("##presentation_formula");
    return formula && formula->WasActive ? formula->Size.y + 20 : 0;
}

}  // namespace lightlab::lab::ui
