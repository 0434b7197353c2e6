// The spot light's falloff plot (docs/lab.md#the-spot-lights-falloff): the curve and the numbers are
// core's (light_plots.cpp: spotFalloff); this file draws them.
#include "app/ui/spot_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "app/ui/draw_helpers.hpp"
#include "app/views/inspection.hpp"
#include "app/views/light_plots.hpp"

namespace lightlab::lab::ui {

namespace {
const ImU32 kFrame = IM_COL32(90, 90, 100, 255);
const ImU32 kText = IM_COL32(170, 170, 180, 255);
const ImU32 kCurve = IM_COL32(255, 200, 90, 255);
const ImU32 kCutoff = IM_COL32(255, 110, 110, 255);
const ImU32 kPin = IM_COL32(120, 220, 255, 255);

struct Axes {
    ImVec2 min, max;
    double alphaMax;
    ImVec2 at(double alphaDeg, double factor) const {
        return ImVec2(min.x + float(alphaDeg / alphaMax) * (max.x - min.x),
                      max.y - float(std::clamp(factor, 0.0, 1.0)) * (max.y - min.y));
    }
};

void drawAxes(ImDrawList* dl, const Axes& ax) {
    dl->AddRect(ax.min, ax.max, kFrame);
    for (double f : {0.25, 0.5, 0.75}) dl->AddLine(ax.at(0, f), ax.at(ax.alphaMax, f), IM_COL32(50, 50, 58, 255));
    dl->AddText(ImVec2(ax.min.x - 14, ax.min.y - 6), kText, "1");
    dl->AddText(ImVec2(ax.min.x - 14, ax.max.y - 8), kText, "0");
    for (int deg = 0; deg <= int(ax.alphaMax); deg += ax.alphaMax > 60 ? 30 : 10) {
        const ImVec2 p = ax.at(deg, 0);
        dl->AddLine(p, ImVec2(p.x, p.y + 4), kFrame);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%d°", deg);
        dl->AddText(ImVec2(p.x - 8, p.y + 5), kText, buf);
    }
}
}  // namespace

void drawSpotPart(const LabState& st, ViewState& view, const Services& ctx, int light, ImVec2 size) {
    const Scene& scene = st.scene;
    const Pin* pin = st.selected();
    const auto pinned = pin ? inspectPin(scene, *pin) : std::nullopt;
    const SpotFalloff f = spotFalloff(scene, light, pinned ? &*pinned : nullptr, 181);
    if (f.light < 0) return;
    ImGui::Text("%s", format(ctx.tr("spot.heading"),
                             {scene.lights[std::size_t(light)].name, numShort(f.exponent), degreesText(f.cutoffDeg)})
                          .c_str());
    const ImVec2 start = ImGui::GetCursorScreenPos();
    const float h = std::max(80.0f, size.y - ImGui::GetTextLineHeightWithSpacing() * 3.2f);
    const float w = std::max(160.0f, std::min(size.x * 0.55f, h * 2.4f));
    const Axes ax{ImVec2(start.x + 24, start.y + 8), ImVec2(start.x + 24 + w, start.y + 8 + h), f.alphaMaxDeg};
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(ImVec2(start.x, start.y), ImVec2(ax.max.x + 8, ax.max.y + 22), IM_COL32(16, 16, 20, 255), 4);
    drawAxes(dl, ax);
    std::vector<ImVec2> pts;
    for (const auto& s : f.samples) pts.push_back(ax.at(s.alphaDeg, s.factor));
    dl->AddPolyline(pts.data(), int(pts.size()), kCurve, 0, 2.0f);
    // The cutoff Θ: beyond it the spot gives nothing.
    const ImVec2 cut = ax.at(f.cutoffDeg, 1);
    drawDashedLine(dl, cut, ImVec2(cut.x, ax.max.y), kCutoff, 1.5f);
    SpotPlotDrawn& drawn = view.overlays.spotPlot;
    drawn.light = light;
    drawn.cutoffX = cut.x;
    drawn.min = {ax.min.x, ax.min.y};
    drawn.max = {ax.max.x, ax.max.y};
    const float right = ax.max.x + 8;  // the plot's backdrop
    std::optional<ImVec4> pinBox;      // where the pin's label went (x0, y0, x1, y1)
    if (f.pinAlphaDeg && f.pinFactor) {
        const double a = std::min(*f.pinAlphaDeg, f.alphaMaxDeg);
        const ImVec2 p = ax.at(a, *f.pinFactor);
        dl->AddLine(ImVec2(p.x, ax.max.y), p, kPin, 1.5f);
        dl->AddCircleFilled(p, 4.5f, kPin);
        const std::string label = format(ctx.tr("spot.pin"), {degreesText(*f.pinAlphaDeg), num(*f.pinFactor)});
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        // Right of the mark, or left of it where the backdrop ends; above it, but inside the plot.
        const float x = p.x + 6 + size.x <= right ? p.x + 6 : std::max(start.x + 2, p.x - 6 - size.x);
        const float y = std::max(start.y + 2, p.y - 18);
        drawLabel(dl, ImVec2(x, y), kPin, label);
        pinBox = ImVec4(x - 3, y - 2, x + size.x + 3, y + size.y + 2);
        drawn.pinX = p.x;
        drawn.pinMarked = true;
    }
    // Θ beside its line, low where the curve has dropped to 0; where the pin's label is there, at the
    // top, and else left of the line.
    const std::string theta = "Θ=" + degreesText(f.cutoffDeg);
    const ImVec2 thetaSize = ImGui::CalcTextSize(theta.c_str());
    auto clear = [&](ImVec2 at) {
        return !pinBox || at.x + thetaSize.x + 3 < pinBox->x || at.x - 3 > pinBox->z ||
               at.y + thetaSize.y + 2 < pinBox->y || at.y - 2 > pinBox->w;
    };
    const float rightOfLine = cut.x + 4 + thetaSize.x <= right ? cut.x + 4 : cut.x - 4 - thetaSize.x;
    ImVec2 at(rightOfLine, ax.max.y - ImGui::GetTextLineHeight() - 6);
    for (const ImVec2 candidate :
         {at, ImVec2(rightOfLine, ax.min.y + 2), ImVec2(cut.x - 4 - thetaSize.x, ax.min.y + 2)})
        if (clear(candidate)) {
            at = candidate;
            break;
        }
    drawLabel(dl, at, kCutoff, theta);
    ImGui::Dummy(ImVec2(w + 32, h + 24));
    ImGui::PushTextWrapPos(0);  // the window's right edge
    ImGui::TextDisabled("%s", ctx.tr(pinned ? "spot.note" : "spot.no_pin"));
    ImGui::PopTextWrapPos();
}

}  // namespace lightlab::lab::ui
