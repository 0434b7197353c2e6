// The formula of the current model with the pixel's numbers, segment by segment, so the
// step-through can highlight its term (formula.hpp builds the segments from core's ShadeResult).
#include <algorithm>
#include <string>
#include <vector>

#include "app/ui/panels.hpp"

namespace lightlab::lab::ui {

void drawFormula(const Services& services, const Formula& formula, const Step* highlight, bool large) {
    ImGui::PushFont(large ? services.fonts.largeMono : services.fonts.mono);
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (std::size_t li = 0; li < formula.lines.size(); ++li) {
        const FormulaLine& line = formula.lines[li];
        const float lineStart = ImGui::GetCursorScreenPos().x;
        constexpr float kIndent = 24;  // continuation lines
        // A segment too long for a line of its own is broken at its spaces, so that it wraps too; the
        // pieces keep their segment's tag (for the highlight) and the first keeps its glue.
        FormulaLine pieces;
        for (const auto& seg : line.segments) {
            if (ImGui::CalcTextSize(seg.text.c_str()).x <= right - lineStart - kIndent) {
                pieces.segments.push_back(seg);
                continue;
            }
            for (std::size_t from = 0; from < seg.text.size();) {
                const std::size_t space = seg.text.find(' ', from);
                const std::size_t to = space == std::string::npos ? seg.text.size() : space + 1;
                FormulaSegment piece = seg;
                piece.text = seg.text.substr(from, to - from);
                piece.glued = from == 0 && seg.glued;
                pieces.segments.push_back(piece);
                from = to;
            }
        }
        std::vector<float> widths;
        for (const auto& seg : pieces.segments) widths.push_back(ImGui::CalcTextSize(seg.text.c_str()).x);
        // Wrap before a segment that would run past the panel's edge, never inside a number.
        const auto breaks = wrapBefore(pieces, widths, right - lineStart, kIndent);
        for (std::size_t si = 0; si < pieces.segments.size(); ++si) {
            const FormulaSegment& seg = pieces.segments[si];
            const ImVec2 size = ImGui::CalcTextSize(seg.text.c_str());
            if (si > 0) {
                ImGui::SameLine(0, 0);
                if (std::find(breaks.begin(), breaks.end(), si) != breaks.end()) {
                    ImGui::NewLine();
                    ImGui::SetCursorScreenPos(ImVec2(lineStart + kIndent, ImGui::GetCursorScreenPos().y));
                }
            }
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
            ImGui::TextUnformatted(seg.text.c_str());
            ImGui::PopStyleColor();
        }
        if (li == 0) ImGui::Separator();
    }
    ImGui::PopFont();
}

}  // namespace lightlab::lab::ui
