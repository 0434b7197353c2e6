// The big area at the top left (all of the window in presentation mode): the 3D view, the table of
// term images per variant (the Phong table), or the side-by-side comparison.
#include "draw_helpers.hpp"
#include "panels.hpp"

namespace lightlab::lab::ui {

namespace {
constexpr ImGuiWindowFlags kFixed = kFixedPanel;
}

void drawMainArea(AppContext& ctx) {
    const Rect& area = ctx.layout.mainArea;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##main", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                        ImGuiWindowFlags_NoScrollWithMouse);
    const ImVec2 inner = ImGui::GetContentRegionAvail();
    const Rect content{ImGui::GetCursorScreenPos(), inner};
    switch (ctx.mainView) {
        case MainView::Scene3D: drawView3D(ctx, content); break;
        case MainView::TermTable:
        case MainView::Compare: {
            // The big versions of the image panels, with the usual padding.
            ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 10));
            ImGui::BeginChild("##mainpanel", inner, false, ImGuiWindowFlags_AlwaysUseWindowPadding | ImGuiWindowFlags_NoScrollbar);
            const ImVec2 avail = ImGui::GetContentRegionAvail();
            if (ctx.state.presentation) ImGui::Dummy(ImVec2(1, 90));  // below the presentation title
            const ImVec2 rest = ImGui::GetContentRegionAvail();
            if (ctx.mainView == MainView::TermTable) drawTermTable(ctx, ctx.state.presentation ? rest : avail);
            else drawComparison(ctx, ctx.state.presentation ? rest : avail);
            ImGui::EndChild();
            ImGui::PopStyleVar();
            break;
        }
    }
    drawErrorBanner(ctx, content);
    if (ctx.state.presentation) drawPresentationOverlay(ctx);
    ImGui::End();
    ImGui::PopStyleVar();
}

void drawBottomPanel(AppContext& ctx) {
    const Rect& area = ctx.layout.bottomLeft;
    if (area.size.x <= 0) return;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    ImGui::Begin((std::string(ctx.tr("panel.images")) + "###bottom").c_str(), nullptr, kFixed);
    if (ImGui::BeginTabBar("##bottomtabs")) {
        auto tab = [&](BottomTab which, const char* key) {
            const ImGuiTabItemFlags flags = ctx.bottomTabForced && ctx.bottomTab == which ? ImGuiTabItemFlags_SetSelected : 0;
            const bool open = ImGui::BeginTabItem((std::string(ctx.tr(key)) + "###" + key).c_str(), nullptr, flags);
            if (open) {
                if (!ctx.bottomTabForced) ctx.bottomTab = which;
                const ImVec2 avail = ImGui::GetContentRegionAvail();
                if (which == BottomTab::Terms) drawTermImages(ctx, avail);
                else if (which == BottomTab::Table) drawTermTable(ctx, avail);
                else drawComparison(ctx, avail);
                ImGui::EndTabItem();
            }
        };
        tab(BottomTab::Terms, "tab.terms");
        tab(BottomTab::Table, "tab.table");
        tab(BottomTab::Compare, "tab.compare");
        ctx.bottomTabForced = false;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void drawErrorBanner(AppContext& ctx, const Rect& area) {
    std::string& message = ctx.state.error;
    if (message.empty()) return;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float wrap = area.size.x - 60;
    const ImVec2 textSize = ImGui::CalcTextSize(message.c_str(), nullptr, false, wrap);
    const ImVec2 a(area.min.x + 8, area.min.y + 8);
    const ImVec2 b(area.min.x + area.size.x - 8, a.y + textSize.y + ImGui::GetTextLineHeight() + 20);
    dl->AddRectFilled(a, b, IM_COL32(120, 20, 20, 235), 4);
    dl->AddRect(a, b, IM_COL32(255, 120, 120, 255), 4, 0, 1.5f);
    dl->AddText(ImVec2(a.x + 10, a.y + 6), IM_COL32(255, 220, 220, 255), ctx.tr("banner.error"));
    dl->AddText(nullptr, 0, ImVec2(a.x + 10, a.y + 8 + ImGui::GetTextLineHeight()), IM_COL32(255, 255, 255, 255),
                message.c_str(), nullptr, wrap);
    ImGui::SetCursorScreenPos(ImVec2(b.x - 30, a.y + 4));
    if (ImGui::SmallButton("x##dismiss")) message.clear();
}

}  // namespace lightlab::lab::ui
