// The big area at the top left (all of the window in presentation mode): the preset's card, and
// below it the 3D view, the table of term images per variant (the Phong table), or the side-by-side
// comparison.
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/photometry_panels.hpp"
#include "app/ui/preset_card.hpp"
#include "app/ui/spectrum_panel.hpp"
#include "app/ui/student_panel.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::lab::ui {

namespace {
constexpr ImGuiWindowFlags kFixed = kFixedPanel;
}

void drawMainArea(AppContext& ctx) {
    const Rect& area = ctx.layout.mainArea;
    const bool presentation = ctx.state.presentation;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin(
        "##main", nullptr,
        kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    const ImVec2 inner = ImGui::GetContentRegionAvail();
    const Rect content{ImGui::GetCursorScreenPos(), inner};
    // The card on top, presentation mode's formula at the bottom, the view in between: nothing of
    // the card or the formula lies over the view (docs/lab.md#layout-and-legibility).
    const float card = drawPresetCard(ctx.state, ctx, ctx, content);
    const float formula = presentationFormulaHeight(ctx.state, ctx);
    const Rect view{{content.min.x, content.min.y + card},
                    {content.size.x, std::max(16.0f, content.size.y - card - formula)}};
    ImGui::SetCursorScreenPos(view.min);
    // Presentation mode's labels over the views (vector names, lights) are zoomed with its text.
    if (presentation) ImGui::PushFont(ctx.fonts.medium);
    switch (ctx.mainView) {
        case MainView::Scene3D: drawView3D(ctx, view); break;
        case MainView::TermTable:
        case MainView::Compare:
        case MainView::StudentDifference: {
            // The big versions of the image panels, with the usual padding.
            ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 10));
            ImGui::BeginChild("##mainpanel", view.size, false,
                              ImGuiWindowFlags_AlwaysUseWindowPadding | ImGuiWindowFlags_NoScrollbar);
            const ImVec2 avail = ImGui::GetContentRegionAvail();
            if (ctx.mainView == MainView::TermTable)
                drawTermTable(ctx.state, ctx, ctx, ctx, avail);
            else if (ctx.mainView == MainView::StudentDifference)
                drawStudentDifference(ctx, avail);
            else
                drawComparison(ctx, avail);
            ImGui::EndChild();
            ImGui::PopStyleVar();
            break;
        }
    }
    if (presentation) ImGui::PopFont();
    if (presentation) drawPresentationOverlay(ctx.state, ctx, ctx);
    ImGui::End();
    ImGui::PopStyleVar();
    // Student mode's banner first; the error banner (when there is one) goes below it.
    const float studentBanner = drawStudentBanner(ctx, view);
    drawErrorBanner(ctx.state, ctx,
                    {{view.min.x, view.min.y + studentBanner}, {view.size.x, view.size.y - studentBanner}});
}

void drawBottomPanel(AppContext& ctx) {
    const Rect& area = ctx.layout.bottomLeft;
    if (area.size.x <= 0) return;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    ImGui::Begin((std::string(ctx.tr("panel.images")) + "###bottom").c_str(), nullptr, kFixed);
    if (ImGui::BeginTabBar("##bottomtabs")) {
        auto tab = [&](BottomTab which, const char* key) {
            const ImGuiTabItemFlags flags =
                ctx.bottomTabForced && ctx.bottomTab == which ? ImGuiTabItemFlags_SetSelected : 0;
            const bool open = ImGui::BeginTabItem((std::string(ctx.tr(key)) + "###" + key).c_str(), nullptr, flags);
            if (open) {
                if (!ctx.bottomTabForced) ctx.bottomTab = which;
                const ImVec2 avail = ImGui::GetContentRegionAvail();
                // A view already filling the big area above is not rendered a second time down here.
                const bool above =
                    (which == BottomTab::Table && ctx.mainView == MainView::TermTable) ||
                    (which == BottomTab::Compare && ctx.mainView == MainView::Compare) ||
                    (which == BottomTab::StudentDifference && ctx.mainView == MainView::StudentDifference);
                if (above)
                    ImGui::TextDisabled("%s", ctx.tr("panel.shown_above"));
                else if (which == BottomTab::Terms)
                    drawTermImages(ctx.state, ctx, ctx, avail);
                else if (which == BottomTab::Table)
                    drawTermTable(ctx.state, ctx, ctx, ctx, avail);
                else if (which == BottomTab::StudentDifference)
                    drawStudentDifference(ctx, avail);
                else if (which == BottomTab::Light)
                    drawLightTab(ctx.state, ctx, ctx, avail);
                else if (which == BottomTab::Spectrum)
                    drawSpectrumTab(ctx.state, ctx, ctx, avail);
                else
                    drawComparison(ctx, avail);
                ImGui::EndTabItem();
            }
        };
        tab(BottomTab::Terms, "tab.terms");
        tab(BottomTab::Table, "tab.table");
        tab(BottomTab::Compare, "tab.compare");
        if (ctx.student.on()) tab(BottomTab::StudentDifference, "tab.student_diff");
        tab(BottomTab::Light, "tab.light");
        if (isSpectral(ctx.state.scene)) tab(BottomTab::Spectrum, "tab.spectrum");
        ctx.bottomTabForced = false;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void drawErrorBanner(LabState& st, const Services& ctx, const Rect& area) {
    std::string& message = st.error;
    if (message.empty()) return;
    // Its own window, submitted after the panels, so it lies above everything in the big area
    // (child windows like the term table's would otherwise cover a banner drawn in the parent).
    beginBannerWindow("##errorbanner", ImVec2(area.min.x + 8, area.min.y + 8), area.size.x - 16,
                      ImVec4(0.47f, 0.08f, 0.08f, 0.95f), ImVec4(1.0f, 0.47f, 0.47f, 1));
    ImGui::TextColored(ImVec4(1, 0.86f, 0.86f, 1), "%s", ctx.tr("banner.error"));
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 24);
    if (ImGui::SmallButton("x##dismiss")) message.clear();
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(message.c_str());
    ImGui::PopTextWrapPos();
    endBannerWindow();
}

}  // namespace lightlab::lab::ui
