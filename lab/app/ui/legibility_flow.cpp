#include "app/ui/legibility_flow.hpp"

namespace lightlab::lab::ui {

namespace {
float entryWidth(const LegendEntry& e, const LegendLook& look) {
    return look.box + look.labelGap + ImGui::CalcTextSize(e.label).x;
}

/// For each entry whether it starts a new line (the first always does).
std::vector<bool> lineStarts(const std::vector<LegendEntry>& entries, float width, const LegendLook& look) {
    std::vector<bool> starts;
    float x = 0;
    for (const LegendEntry& e : entries) {
        const float w = entryWidth(e, look);
        const bool fits = !starts.empty() && x + look.itemGap + w <= width;
        starts.push_back(!fits);
        x = fits ? x + look.itemGap + w : w;
    }
    return starts;
}
}  // namespace

float flowingLegendHeight(const std::vector<LegendEntry>& entries, const char* note, float width,
                          const LegendLook& look) {
    int lines = 0;
    for (const bool start : lineStarts(entries, width, look)) lines += start ? 1 : 0;
    const float noteHeight = note && *note ? ImGui::CalcTextSize(note, nullptr, false, width).y : 0;
    return float(lines) * ImGui::GetTextLineHeightWithSpacing() + noteHeight + ImGui::GetStyle().ItemSpacing.y;
}

void drawFlowingLegend(const std::vector<LegendEntry>& entries, const char* note, float width, const LegendLook& look) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float left = ImGui::GetCursorScreenPos().x;
    const auto starts = lineStarts(entries, width, look);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (!starts[i])
            ImGui::SameLine(0, look.itemGap);
        else
            ImGui::SetCursorScreenPos(ImVec2(left, ImGui::GetCursorScreenPos().y));
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float h = ImGui::GetTextLineHeight();
        const float y = p.y + h * look.heightAt;
        dl->AddRectFilled(ImVec2(p.x, y - look.halfThickness), ImVec2(p.x + look.length, y + look.halfThickness),
                          entries[i].colour);
        ImGui::Dummy(ImVec2(look.box, h));
        ImGui::SameLine(0, look.labelGap);
        ImGui::TextUnformatted(entries[i].label);
    }
    if (!note || !*note) return;
    ImGui::SetCursorScreenPos(ImVec2(left, ImGui::GetCursorScreenPos().y));
    ImGui::PushTextWrapPos(left - ImGui::GetWindowPos().x + width);
    ImGui::TextDisabled("%s", note);
    ImGui::PopTextWrapPos();
}

}  // namespace lightlab::lab::ui
