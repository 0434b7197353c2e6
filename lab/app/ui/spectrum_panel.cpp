// The spectrum tab: three plots over 380-780 nm and the numbers of the pinned pixel and its lights
// (docs/spectral.md#in-the-lab). Every number comes from app/views/spectrum_view.hpp (core's).
#include "app/ui/spectrum_panel.hpp"

#include <algorithm>
#include <cstdio>

#include "app/ui/draw_helpers.hpp"
#include "app/views/spectrum_view.hpp"

namespace lightlab::lab::ui {

namespace {

/// Colours of the curves: lights warm, reflectances cool, the colour-matching functions as their names.
ImU32 lightColour(int j) {
    static const ImU32 palette[] = {IM_COL32(255, 200, 80, 255), IM_COL32(255, 120, 200, 255),
                                    IM_COL32(120, 230, 255, 255), IM_COL32(200, 255, 120, 255)};
    return palette[std::size_t(j) % 4];
}
constexpr ImU32 kDiffuse = IM_COL32(235, 235, 235, 255);
constexpr ImU32 kSpecular = IM_COL32(150, 150, 160, 255);
ImU32 curveColour(const SpectrumCurve& c) {
    switch (c.kind) {
        case SpectrumCurve::Kind::Light:
        case SpectrumCurve::Kind::DiffuseProduct:
        case SpectrumCurve::Kind::SpecularProduct: return lightColour(c.light);
        case SpectrumCurve::Kind::Diffuse: return kDiffuse;
        case SpectrumCurve::Kind::Specular: return kSpecular;
        case SpectrumCurve::Kind::ColourMatching:
            return c.key == "x_bar"   ? IM_COL32(255, 90, 90, 255)
                   : c.key == "y_bar" ? IM_COL32(90, 230, 90, 255)
                                      : IM_COL32(100, 140, 255, 255);
    }
    return kDiffuse;
}

ImVec4 swatch(const Color& c) {
    auto f = [](double v) { return float(std::clamp(v, 0.0, 1.0)); };
    return ImVec4(f(c.r), f(c.g), f(c.b), 1);
}

/// One plot: a frame, the wavelength axis 380-780 nm and the given curves, each scaled by its own
/// factor (lights to their peak, products by the light's peak so that they lie below r_d).
struct PlotCurve {
    const SpectrumCurve* curve;
    double scale;
    bool dashed;
};

void drawPlot(SpectrumPanelUi& ui, const char* title, float titleHeight, const SpectrumView& v,
              const std::vector<PlotCurve>& curves, double top, ImVec2 size) {
    ImGui::BeginGroup();
    // The title wraps within the plot's width; every plot reserves the tallest title's height.
    const float titleTop = ImGui::GetCursorPosY();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + size.x);
    ImGui::TextWrapped("%s", title);
    ImGui::PopTextWrapPos();
    ImGui::SetCursorPosY(titleTop + titleHeight);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float axisText = ImGui::GetTextLineHeight();
    const ImVec2 box(size.x, std::max(30.0f, size.y - titleHeight - axisText - 3 * ImGui::GetStyle().ItemSpacing.y));
    ImGui::Dummy(box);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRect(p0, ImVec2(p0.x + box.x, p0.y + box.y), IM_COL32(110, 110, 120, 255));
    auto at = [&](double nm, double value) {
        return ImVec2(p0.x + float((nm - 380) / 400) * box.x,
                      p0.y + box.y - float(std::clamp(value / top, 0.0, 1.0)) * (box.y - 2));
    };
    for (double nm = 400; nm < 780; nm += 100)
        dl->AddLine(at(nm, 0), ImVec2(at(nm, 0).x, p0.y), IM_COL32(60, 60, 66, 255));
    for (const PlotCurve& pc : curves) {
        const auto& values = pc.curve->values;
        if (values.size() != v.nm.size() || values.empty()) continue;
        std::vector<ImVec2> points;
        for (std::size_t i = 0; i < values.size(); ++i) points.push_back(at(v.nm[i], values[i] * pc.scale));
        const ImU32 colour = curveColour(*pc.curve);
        if (pc.dashed) {
            for (std::size_t i = 0; i + 1 < points.size(); i += 2) dl->AddLine(points[i], points[i + 1], colour, 1.5f);
        } else {
            dl->AddPolyline(points.data(), int(points.size()), colour, ImDrawFlags_None, 1.5f);
        }
        ui.curvesDrawn.push_back(pc.curve->key);
    }
    ImGui::TextDisabled("380");
    ImGui::SameLine(std::max(0.0f, box.x - ImGui::CalcTextSize("780 nm").x));
    ImGui::TextDisabled("780 nm");
    ImGui::EndGroup();
    ++ui.plots;
}

double peakOf(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, x);
    return m > 0 ? m : 1;
}

/// Numbers such as "(0.371, 0.312, 0.146)": on one line where they fit, else one per line (ImGui's
/// word wrap would break them at the decimal point).
void numbersText(const std::vector<std::string>& parts) {
    std::string line;
    for (std::size_t i = 0; i < parts.size(); ++i) line += (i ? "  " : "") + parts[i];
    if (ImGui::CalcTextSize(line.c_str()).x <= ImGui::GetContentRegionAvail().x) {
        ImGui::TextUnformatted(line.c_str());
        return;
    }
    for (const std::string& p : parts) ImGui::TextUnformatted(p.c_str());
}

std::vector<std::string> triple(const char* a, double x, const char* b, double y, const char* c, double z) {
    char buf[3][48];
    std::snprintf(buf[0], sizeof buf[0], "%s%.4f", a, x);
    std::snprintf(buf[1], sizeof buf[1], "%s%.4f", b, y);
    std::snprintf(buf[2], sizeof buf[2], "%s%.4f", c, z);
    return {buf[0], buf[1], buf[2]};
}

void drawNumbers(const Translator& tr, const SpectrumView& v) {
    char buf[200];
    textWrappedAtSpaces(format(tr("spectrum.pixel"), {v.objectName, numShort(v.bandNm)}));
    numbersText(triple("X ", v.xyz.X, "Y ", v.xyz.Y, "Z ", v.xyz.Z));
    auto rgbLine = [&](const char* key, const Color& c) {
        ImGui::ColorButton((std::string("##") + key).c_str(), swatch(c), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        ImGui::SameLine();
        ImGui::TextWrapped("%s", tr(key));
        numbersText(triple("R ", c.r, "G ", c.g, "B ", c.b));
    };
    rgbLine("spectrum.rgb_spectral", v.rgbSpectral);
    rgbLine("spectrum.rgb_model", v.rgbModel);
    ImGui::Separator();
    for (const LightColour& l : v.lights) {
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(lightColour(l.light)), "%s", l.name.c_str());
        if (!l.known) {
            ImGui::TextWrapped("%s", l.error.c_str());
            continue;
        }
        const auto& s = l.summary;
        std::vector<std::string> xy = triple("x ", s.xy5.x, "y ", s.xy5.y, "", 0);
        xy.pop_back();
        numbersText(xy);
        ImGui::TextWrapped("%s",
                           format(tr("spectrum.light_colour"), {std::to_string(int(s.cct1.kelvin + 0.5))}).c_str());
        std::snprintf(buf, sizeof buf, "Ra %.1f", s.rendering.ra);
        textWrappedAtSpaces(buf);
        std::string r;
        for (int i = 0; i < 14; ++i) {
            std::snprintf(buf, sizeof buf, "R%d %.0f%s", i + 1, s.rendering.special[std::size_t(i)],
                          i < 13 ? "  " : "");
            r += buf;
        }
        ImGui::TextWrapped("%s", r.c_str());
    }
    ImGui::Separator();
    ImGui::TextWrapped("%s", tr("spectrum.legend"));
}

}  // namespace

void drawSpectrumTab(const LabState& st, ViewState& view, const Services& ctx, ImVec2 size) {
    SpectrumPanelUi& ui = view.spectrum;
    ui = SpectrumPanelUi{};
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ui.rect[0] = origin.x;
    ui.rect[1] = origin.y;
    ui.rect[2] = size.x;
    ui.rect[3] = size.y;
    const Pin* pin = inspectedPin(st, view);
    const SpectrumView v = spectrumView(st.scene, pin);
    if (!v.spectral) {
        ImGui::TextWrapped("%s", ctx.tr("spectrum.not_spectral"));
        return;
    }
    if (!v.hasPoint) {
        ImGui::TextWrapped("%s", ctx.tr("spectrum.no_pixel"));
        return;
    }
    ui.drawn = true;
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float plotsWidth = std::floor(size.x * 0.64f);
    const float plotWidth = std::max(40.0f, (plotsWidth - 3 * gap) / 3);
    ImGui::BeginChild("##spectrum_plots", ImVec2(plotsWidth, size.y), false, ImGuiWindowFlags_NoScrollbar);
    const ImVec2 plotSize(plotWidth, ImGui::GetContentRegionAvail().y);
    std::vector<PlotCurve> lights, reflected, cmf;
    double cmfTop = 0;
    auto lightPeak = [&](int light) {
        for (const SpectrumCurve& c : v.curves)
            if (c.kind == SpectrumCurve::Kind::Light && c.light == light) return peakOf(c.values);
        return 1.0;
    };
    for (const SpectrumCurve& c : v.curves) {
        switch (c.kind) {
            case SpectrumCurve::Kind::Light: lights.push_back({&c, 1 / peakOf(c.values), false}); break;
            case SpectrumCurve::Kind::Diffuse:
            case SpectrumCurve::Kind::Specular:
                reflected.push_back({&c, 1, c.kind == SpectrumCurve::Kind::Specular});
                break;
            case SpectrumCurve::Kind::DiffuseProduct: reflected.push_back({&c, 1 / lightPeak(c.light), false}); break;
            case SpectrumCurve::Kind::SpecularProduct: reflected.push_back({&c, 1 / lightPeak(c.light), true}); break;
            case SpectrumCurve::Kind::ColourMatching:
                cmf.push_back({&c, 1, false});
                cmfTop = std::max(cmfTop, peakOf(c.values));
                break;
        }
    }
    const char* titles[3] = {ctx.tr("spectrum.plot_lights"), ctx.tr("spectrum.plot_reflected"),
                             ctx.tr("spectrum.plot_cmf")};
    float titleHeight = 0;
    for (const char* t : titles)
        titleHeight = std::max(titleHeight, ImGui::CalcTextSize(t, nullptr, false, plotWidth).y);
    titleHeight += ImGui::GetStyle().ItemSpacing.y;
    drawPlot(ui, titles[0], titleHeight, v, lights, 1.05, plotSize);
    ImGui::SameLine();
    drawPlot(ui, titles[1], titleHeight, v, reflected, 1.05, plotSize);
    ImGui::SameLine();
    drawPlot(ui, titles[2], titleHeight, v, cmf, cmfTop * 1.05, plotSize);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("##spectrum_numbers", ImVec2(0, size.y), true);
    drawNumbers(ctx.tr, v);
    ImGui::EndChild();
}

}  // namespace lightlab::lab::ui
