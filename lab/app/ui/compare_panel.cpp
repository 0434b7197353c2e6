// Side-by-side comparison of two settings of one scene (the scene as edited, or any of the file's
// variants: point vs directional, Phong vs Blinn-Phong, ...) with the difference image |A − B|.
#include <algorithm>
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
        RenderRequest r = sceneRequest(ctx.state, ctx, w, h, Term::Total);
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
void differenceStageCombo(AppContext& ctx) {
    const char* names[] = {ctx.tr("compare.stage_auto"), ctx.tr("compare.stage_displayed"),
                           ctx.tr("compare.stage_linear")};
    int stage = int(ctx.overlays.difference);
    const float width = comboWidthFor({names[0], names[1], names[2]});
    sameLineIfRoom(width + ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize("(?)").x);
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
    // The controls in one row where the panel is wide, flowing onto more rows where it is narrow;
    // each combo as wide as its longest entry, so no variant's name is cut.
    std::vector<std::string> sides;
    for (int k = -1; k < int(st.loaded.variants.size()); ++k) sides.push_back(variantLabel(st, k, ctx.tr));
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float comboWidth = std::min(comboWidthFor(sides), std::max(60.0f, size.x - 40));
    ImGui::TextUnformatted(ctx.tr("compare.a"));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(comboWidth);
    sideCombo(ctx, "##a", sel.a);
    sameLineIfRoom(ImGui::CalcTextSize(ctx.tr("compare.b")).x + spacing + comboWidth);
    ImGui::TextUnformatted(ctx.tr("compare.b"));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(comboWidth);
    sideCombo(ctx, "##b", sel.b);
    constexpr float kGainWidth = 110;
    sameLineIfRoom(kGainWidth + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(ctx.tr("compare.gain")).x);
    ImGui::SetNextItemWidth(kGainWidth);
    ImGui::SliderFloat(ctx.tr("compare.gain"), &sel.gain, 1, 64, "×%.0f", ImGuiSliderFlags_Logarithmic);
    differenceStageCombo(ctx);

    const Scene& sceneA = compareScene(st, sel.a);
    // The images' labels wrap within their column; the row of images takes the height left.
    const float boxWidth = std::floor((size.x - 2 * spacing) / 3);
    int labelLines = 1;
    std::vector<std::string> labels;
    for (const std::string& l : sides) labels.push_back("A: " + l);
    for (const char* key : {"compare.difference_displayed", "compare.difference_linear"})
        labels.push_back(format(ctx.tr(key), {numShort(sel.gain)}));
    for (const std::string& l : labels) {
        const std::string wrapped = wrappedAtSpaces(l, boxWidth);
        labelLines = std::max(labelLines, 1 + int(std::count(wrapped.begin(), wrapped.end(), '\n')));
    }
    const float statsHeight =
        ImGui::GetTextLineHeightWithSpacing() * (2.2f + float(labelLines));  // stats: up to 2 lines
    const float controlsHeight = ImGui::GetCursorPosY() - ImGui::GetCursorStartPos().y;
    const ImVec2 box(boxWidth, std::max(16.0f, size.y - statsHeight - controlsHeight));
    const Rect fitted = fitImage({{0, 0}, box}, sceneA.width, sceneA.height);
    const int w = int(fitted.size.x), h = int(fitted.size.y);
    if (drawGlobalComparison(ctx, box, w, h)) return;  // a side beyond the local model (global_lab.cpp)
    ManagedImage& ma = ctx.images.request("compare.a", sideRequest(ctx, sel.a, w, h), 20);
    ManagedImage& mb = ctx.images.request("compare.b", sideRequest(ctx, sel.b, w, h), 21);

    auto labelled = [&](ManagedImage* m, const std::string& label, bool diff) {
        ImGui::BeginGroup();
        // Each label padded with empty lines to as many as the longest: the three images start at one height.
        std::string wrapped = wrappedAtSpaces(label, box.x);
        const int lines = 1 + int(std::count(wrapped.begin(), wrapped.end(), '\n'));
        for (int k = lines; k < labelLines; ++k) wrapped += "\n ";  // (a last empty line would not count)
        ImGui::TextUnformatted(wrapped.c_str());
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
        textWrappedAtSpaces(format(ctx.tr(displayed ? "compare.stats_displayed" : "compare.stats_linear"),
                                   {num(ctx.compareMaxDiff), num(ctx.compareMeanDiff)}));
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
