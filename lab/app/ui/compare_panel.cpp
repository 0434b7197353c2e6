// Side-by-side comparison of two settings of one scene (the scene as edited, or any of the file's
// variants: point vs directional, Phong vs Blinn-Phong, ...) with the difference image |A − B|.
#include <cmath>

#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/views/image_ops.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

namespace {
bool sideCombo(AppContext& ctx, const char* id, int& side) {
    bool changed = false;
    const int variants = int(ctx.state.loaded.variants.size());
    if (ImGui::BeginCombo(id, variantLabel(ctx.state, side, ctx.tr).c_str())) {
        for (int k = -1; k < variants; ++k)
            if (ImGui::Selectable((variantLabel(ctx.state, k, ctx.tr) + "##" + std::to_string(k)).c_str(), k == side)) {
                side = k;
                changed = true;
            }
        ImGui::EndCombo();
    }
    return changed;
}

RenderRequest sideRequest(const AppContext& ctx, int side, int w, int h) {
    if (side < 0) {
        RenderRequest r = sceneRequest(ctx, w, h, Term::Total);
        r.falseColour = false;
        r.impl.reset();  // variants are core's images: both sides from the same code, also in student mode
        return r;
    }
    return variantRequest(ctx, compareScene(ctx.state, side), w, h, Term::Total);
}

/// Tooltip with both sides' values at the hovered pixel (core's explained path on each scene).
void compareTooltip(AppContext& ctx, const Rect& drawn) {
    if (!ImGui::IsItemHovered()) return;
    const Scene& a = compareScene(ctx.state, ctx.state.compare.a);
    const Scene& b = compareScene(ctx.state, ctx.state.compare.b);
    const auto p = scenePixelAt(a, drawn, ImGui::GetIO().MousePos);
    if (!p) return;
    auto value = [&](const Scene& s) -> std::string {
        const int px = std::min(p->first * s.width / std::max(1, a.width), s.width - 1);
        const int py = std::min(p->second * s.height / std::max(1, a.height), s.height - 1);
        const Pin pin{px, py, tracePixel(s, px, py, s.width, s.height)};
        const auto r = inspectPin(s, pin);
        return r ? rgbText(r->total) : std::string(ctx.tr("inspector.no_object"));
    };
    ImGui::BeginTooltip();
    ImGui::Text("%s", format(ctx.tr("compare.tooltip"),
                             {std::to_string(p->first), std::to_string(p->second), value(a), value(b)})
                          .c_str());
    ImGui::EndTooltip();
}
/// Which difference: after the display step, of the linear values, or the first where A and B differ
/// only in the display step (app/views/image_ops.hpp).
void differenceStageCombo(AppContext& ctx, float width) {
    const char* names[] = {ctx.tr("compare.stage_auto"), ctx.tr("compare.stage_displayed"),
                           ctx.tr("compare.stage_linear")};
    int stage = int(ctx.overlays.difference);
    ImGui::SetNextItemWidth(width);
    if (ImGui::Combo("##stage", &stage, names, 3)) ctx.overlays.difference = DifferenceStage(stage);
    helpMarker(ctx.tr("compare.stage_tip"));
}

/// The stage the difference image shows for the chosen setting.
DifferenceStage stageToShow(const AppContext& ctx) {
    if (ctx.overlays.difference != DifferenceStage::Auto) return ctx.overlays.difference;
    const Scene& a = compareScene(ctx.state, ctx.state.compare.a);
    const Scene& b = compareScene(ctx.state, ctx.state.compare.b);
    return differOnlyInDisplay(a, b) ? DifferenceStage::Displayed : DifferenceStage::Linear;
}
}  // namespace

void drawComparison(AppContext& ctx, ImVec2 size) {
    LabState& st = ctx.state;
    CompareSelection& sel = st.compare;
    ImGui::TextUnformatted(ctx.tr("compare.a"));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::min(220.0f, size.x * 0.2f));
    sideCombo(ctx, "##a", sel.a);
    ImGui::SameLine();
    ImGui::TextUnformatted(ctx.tr("compare.b"));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::min(220.0f, size.x * 0.2f));
    sideCombo(ctx, "##b", sel.b);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::min(160.0f, size.x * 0.14f));
    ImGui::SliderFloat(ctx.tr("compare.gain"), &sel.gain, 1, 64, "×%.0f", ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    differenceStageCombo(ctx, std::min(220.0f, size.x * 0.22f));

    const Scene& sceneA = compareScene(st, sel.a);
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float statsHeight = ImGui::GetTextLineHeightWithSpacing() * 2.2f;
    const ImVec2 box(std::floor((size.x - 2 * spacing) / 3),
                     std::max(16.0f, size.y - statsHeight - ImGui::GetFrameHeightWithSpacing()));
    const Rect fitted = fitImage({{0, 0}, box}, sceneA.width, sceneA.height);
    const int w = int(fitted.size.x), h = int(fitted.size.y);
    if (drawGlobalComparison(ctx, box, w, h)) return;  // a side beyond the local model (global_lab.cpp)
    ManagedImage& ma = ctx.images.request("compare.a", sideRequest(ctx, sel.a, w, h), 20);
    ManagedImage& mb = ctx.images.request("compare.b", sideRequest(ctx, sel.b, w, h), 21);

    auto labelled = [&](ManagedImage* m, const std::string& label, bool diff) {
        ImGui::BeginGroup();
        ImGui::TextUnformatted(label.c_str());
        Rect drawn;
        if (diff) {
            const ImVec2 cursor = ImGui::GetCursorScreenPos();
            drawn = fitImage({cursor, box}, sceneA.width, sceneA.height);
            if (ctx.diffTexture.valid() && ctx.compareReady)
                ImGui::GetWindowDrawList()->AddImage(ctx.diffTexture.id(), drawn.min, drawn.max());
            else
                ImGui::GetWindowDrawList()->AddRectFilled(drawn.min, drawn.max(), IM_COL32(30, 30, 34, 255));
            ImGui::Dummy(box);
        } else {
            drawn = drawBankImage(*m, box, sceneA.width, sceneA.height);
        }
        compareTooltip(ctx, drawn);
        ImGui::EndGroup();
    };
    labelled(&ma, "A: " + variantLabel(st, sel.a, ctx.tr), false);
    ImGui::SameLine();
    labelled(&mb, "B: " + variantLabel(st, sel.b, ctx.tr), false);
    ImGui::SameLine();
    const bool displayed = ctx.overlays.differenceShown == DifferenceStage::Displayed;
    labelled(
        nullptr,
        format(ctx.tr(displayed ? "compare.difference_displayed" : "compare.difference_linear"), {numShort(sel.gain)}),
        true);

    if (ctx.compareReady)
        ImGui::Text("%s", format(ctx.tr(displayed ? "compare.stats_displayed" : "compare.stats_linear"),
                                 {num(ctx.compareMaxDiff), num(ctx.compareMeanDiff)})
                              .c_str());
    else
        ImGui::TextDisabled("%s", ctx.tr("compare.rendering"));
}

void updateDifferenceImage(AppContext& ctx) {
    ManagedImage* ma = ctx.images.find("compare.a");
    ManagedImage* mb = ctx.images.find("compare.b");
    if (!ma || !mb || !ma->requested || !mb->requested) return;
    ctx.compareReady = ma->image.refined() && mb->image.refined() && ma->image.matches(ma->request) &&
                       mb->image.matches(mb->request) && ma->image.width() == mb->image.width() &&
                       ma->image.height() == mb->image.height();
    const float gain = ctx.state.compare.gain;
    if (!ctx.compareReady) return;
    ViewOverlays& ov = ctx.overlays;
    if (ma->image.version() == ctx.diffVersionA && mb->image.version() == ctx.diffVersionB && gain == ctx.diffGain &&
        ov.difference == ov.differenceChoiceUsed && ctx.diffTexture.valid())
        return;
    ov.differenceShown = stageToShow(ctx);
    ov.differenceChoiceUsed = ov.difference;
    const DifferenceImage d =
        ov.differenceShown == DifferenceStage::Displayed
            ? displayedDifferenceImage(ma->image.linear(), compareScene(ctx.state, ctx.state.compare.a).display,
                                       mb->image.linear(), compareScene(ctx.state, ctx.state.compare.b).display, gain)
            : differenceImage(ma->image.linear(), mb->image.linear(), gain);
    ctx.diffTexture.upload(ma->image.width(), ma->image.height(), d.rgba);
    ctx.compareMaxDiff = d.maxDifference;
    ctx.compareMeanDiff = d.meanDifference;
    ctx.diffVersionA = ma->image.version();
    ctx.diffVersionB = mb->image.version();
    ctx.diffGain = gain;
}

}  // namespace lightlab::lab::ui
