// The formula of the current model with the pixel's numbers, segment by segment, so the
// step-through can highlight its term (formula.hpp builds the segments from core's ShadeResult).
#include <string>
#include <utility>
#include <vector>

#include "app/ui/panels.hpp"

namespace lightlab::lab::ui {

void drawFormula(AppContext& ctx, const Formula& formula, const Step* highlight, bool large) {
    ImGui::PushFont(large ? ctx.fonts.largeMono : ctx.fonts.mono);
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (std::size_t li = 0; li < formula.lines.size(); ++li) {
        const FormulaLine& line = formula.lines[li];
        const float lineStart = ImGui::GetCursorScreenPos().x;
        bool first = true;
        // A segment too long for a line of its own is broken at its spaces, so that it wraps too.
        std::vector<std::pair<const FormulaSegment*, std::string>> pieces;
        for (const auto& seg : line.segments) {
            if (ImGui::CalcTextSize(seg.text.c_str()).x <= right - lineStart - 24) {
                pieces.emplace_back(&seg, seg.text);
                continue;
            }
            std::size_t from = 0;
            while (from < seg.text.size()) {
                const std::size_t space = seg.text.find(' ', from);
                const std::size_t to = space == std::string::npos ? seg.text.size() : space + 1;
                pieces.emplace_back(&seg, seg.text.substr(from, to - from));
                from = to;
            }
        }
        for (const auto& [segment, text] : pieces) {
            const FormulaSegment& seg = *segment;
            const ImVec2 size = ImGui::CalcTextSize(text.c_str());
            if (!first) {
                ImGui::SameLine(0, 0);
                // Wrap before a segment that would run past the panel's edge.
                if (ImGui::GetCursorScreenPos().x + size.x > right && ImGui::GetCursorScreenPos().x > lineStart + 40) {
                    ImGui::NewLine();
                    ImGui::SetCursorScreenPos(ImVec2(lineStart + 24, ImGui::GetCursorScreenPos().y));
                }
            }
            first = false;
            const bool lit = highlight && isHighlighted(seg, *highlight);
            const ImVec2 p = ImGui::GetCursorScreenPos();
            if (lit) {
                dl->AddRectFilled(ImVec2(p.x - 1, p.y - 1), ImVec2(p.x + size.x + 1, p.y + size.y + 1),
                                  IM_COL32(110, 80, 10, 255), 3);
                ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(highlightColor()));
            } else if (li == 0) {
                ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.85f, 0.9f, 1.0f, 1));
            } else {
                ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_Text));
            }
            ImGui::TextUnformatted(text.c_str());
            ImGui::PopStyleColor();
        }
        if (li == 0) ImGui::Separator();
    }
    ImGui::PopFont();
}

}  // namespace lightlab::lab::ui
