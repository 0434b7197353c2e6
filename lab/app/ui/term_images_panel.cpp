// Term images: ambient, diffuse, specular and total side by side (core's renderImage with
// --term), and the table of them per variant -- for the phong-table preset, the lecture's Phong table
// (rows φ = 60°, 25°, 0°; columns ambient, diffuse, specular, total).
#include <algorithm>
#include <cmath>

#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"

namespace lightlab::lab::ui {

namespace {
const Term kTerms[4] = {Term::Ambient, Term::Diffuse, Term::Specular, Term::Total};
const char* kTermKeys[4] = {"term.ambient", "term.diffuse", "term.specular", "term.total"};
const char* kTermFormulaKeys[4] = {"term.ambient_formula", "term.diffuse_formula", "term.specular_formula",
                                   "term.total_formula"};

/// Hovering a term image inspects that pixel, as in the 3D view.
void hoverToInspect(LabState& st, const Rect& drawn) {
    if (!ImGui::IsItemHovered()) return;
    const Scene& scene = st.scene;
    if (auto p = scenePixelAt(scene, drawn, ImGui::GetIO().MousePos)) {
        Pin hover{p->first, p->second, tracePixel(scene, p->first, p->second, scene.width, scene.height)};
        if (hover.hit.hit()) st.hover = hover;
    }
}
}  // namespace

void drawTermImages(LabState& st, DerivedImages& derived, const Services& ctx, ImVec2 size) {
    const Scene& scene = st.scene;
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float cellWidth = std::floor((size.x - 3 * spacing) / 4);
    // Each caption wraps within its column; the images start below the tallest.
    float formulaHeight = 0;
    for (const char* key : kTermFormulaKeys)
        formulaHeight = std::max(formulaHeight, ImGui::CalcTextSize(ctx.tr(key), nullptr, false, cellWidth).y);
    const float labelHeight = ImGui::GetTextLineHeightWithSpacing() + formulaHeight + ImGui::GetStyle().ItemSpacing.y;
    const ImVec2 box(cellWidth, std::max(20.0f, size.y - labelHeight - 4));
    const Rect fitted = fitImage({{0, 0}, box}, scene.width, scene.height);
    for (int k = 0; k < 4; ++k) {
        if (k) ImGui::SameLine();
        ImGui::BeginGroup();
        const ImVec2 top = ImGui::GetCursorScreenPos();
        ImGui::TextUnformatted(ctx.tr(kTermKeys[k]));
        if (kTerms[k] == Term::Ambient) {  // why the ambient term exists: what the local model leaves out
            ImGui::SameLine();
            helpMarker(ctx.tr("view3d.local_model"));
        }
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + cellWidth);
        ImGui::TextDisabled("%s", ctx.tr(kTermFormulaKeys[k]));
        ImGui::PopTextWrapPos();
        ImGui::SetCursorScreenPos(ImVec2(top.x, top.y + labelHeight));
        ManagedImage& m =
            derived.images.request(std::string("term.") + std::string(toString(kTerms[k])),
                                   sceneRequest(st, ctx, int(fitted.size.x), int(fitted.size.y), kTerms[k]), 10 + k);
        const Rect drawn = drawBankImage(m, box, scene.width, scene.height);
        hoverToInspect(st, drawn);
        ImGui::EndGroup();
    }
}

void drawTermTable(const LabState& st, const ViewState& view, DerivedImages& derived, const Services& ctx,
                   ImVec2 size) {
    const auto& variants = st.loaded.variants;
    if (variants.empty()) {
        ImGui::TextWrapped("%s", ctx.tr("table.no_variants"));
        return;
    }
    const bool phongTable = st.presetName == "phong-table";
    // Large type when it fills the window in presentation mode.
    const bool large = st.presentation && view.mainView == MainView::TermTable;
    if (large) ImGui::PushFont(ctx.fonts.medium);
    // The title wraps where the panel is narrow; the rows share what is left below it.
    const char* title = phongTable ? ctx.tr("table.phong_title") : ctx.tr("table.title");
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + size.x);
    ImGui::TextUnformatted(title);
    ImGui::PopTextWrapPos();
    const float rowLabelWidth = std::min(170.0f, size.x * 0.18f);
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float headerHeight = ImGui::CalcTextSize(title, nullptr, false, size.x).y + ImGui::GetStyle().ItemSpacing.y +
                               ImGui::GetTextLineHeightWithSpacing();
    const int rows = int(variants.size());
    // The rows' scrollbar (where they scroll) takes its width from the cells, not from the last column.
    const float cellWidth = std::floor((size.x - rowLabelWidth - 4 * spacing - ImGui::GetStyle().ScrollbarSize) / 4);
    const float cellHeight =
        std::floor((size.y - headerHeight - float(rows) * ImGui::GetStyle().ItemSpacing.y) / float(rows));
    const ImVec2 box(cellWidth, std::max(16.0f, cellHeight));
    // Column headings (the lecture's ρ_ambient, ρ_diffuse, ρ_specular, ρ_total), then one row per variant.
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    auto cellX = [&](int k) { return origin.x + rowLabelWidth + spacing + float(k) * (cellWidth + spacing); };
    for (int k = 0; k < 4; ++k) {
        const float w = ImGui::CalcTextSize(ctx.tr(kTermKeys[k])).x;
        ImGui::SetCursorScreenPos(ImVec2(std::floor(cellX(k) + (cellWidth - w) / 2), origin.y));
        ImGui::TextUnformatted(ctx.tr(kTermKeys[k]));
    }
    // The rows in a child window of their own: a row is as tall as its wrapped name where that is
    // taller than the images (many variants in a small panel), and the rows then scroll.
    const float headingsHeight = ImGui::GetTextLineHeightWithSpacing();
    ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + headingsHeight));
    const ImVec2 rowsSize(
        size.x, std::max(16.0f, size.y - (headerHeight - ImGui::GetTextLineHeightWithSpacing()) - headingsHeight));
    ImGui::BeginChild("##term_rows", rowsSize, false, ImGuiWindowFlags_NoBackground);
    const ImVec2 rowsOrigin = ImGui::GetCursorScreenPos();
    auto rowCellX = [&](int k) { return cellX(k) - origin.x + rowsOrigin.x; };
    float y = rowsOrigin.y;
    for (int v = 0; v < rows; ++v) {
        const Scene& variant = *variants[std::size_t(v)].scene;
        const Rect fitted = fitImage({{0, 0}, box}, variant.width, variant.height);
        const std::string& label = variants[std::size_t(v)].label.get(langCode(ctx.tr.lang()));
        const float labelHeight = ImGui::CalcTextSize(label.c_str(), nullptr, false, rowLabelWidth).y;
        const float rowHeight = std::max(box.y, labelHeight);
        // One pixel in from the child's clip rectangle: a glyph such as T reaches left of its pen position.
        const float labelX = std::ceil(std::max(rowsOrigin.x, ImGui::GetWindowDrawList()->GetClipRectMin().x)) + 1;
        ImGui::SetCursorScreenPos(ImVec2(labelX, std::floor(y + (rowHeight - labelHeight) / 2)));
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + rowLabelWidth - (labelX - rowsOrigin.x));
        ImGui::TextUnformatted(label.c_str());
        ImGui::PopTextWrapPos();
        for (int k = 0; k < 4; ++k) {
            ImGui::SetCursorScreenPos(ImVec2(rowCellX(k), y));
            ManagedImage& m = derived.images.request(
                "table." + std::to_string(v) + "." + std::string(toString(kTerms[k])),
                variantRequest(derived, variant, int(fitted.size.x), int(fitted.size.y), kTerms[k]), 30 + 4 * v + k);
            drawBankImage(m, box, variant.width, variant.height);
        }
        y += rowHeight + ImGui::GetStyle().ItemSpacing.y;
    }
    ImGui::SetCursorScreenPos(ImVec2(rowsOrigin.x, y));
    ImGui::Dummy(ImVec2(1, 0));
    ImGui::EndChild();
    if (large) ImGui::PopFont();
}

}  // namespace lightlab::lab::ui
