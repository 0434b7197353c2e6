// The Light tab of the Images panel (docs/lab.md#goniometric-and-area-lights): a goniometric light as on a luminaire's data sheet —
// the polar diagram of two vertical sections (C-planes φ / φ + 180° and φ + 90° / φ + 270°, candela
// rings), the photometric solid r(ω) = I(ω) ω to orbit, the IES file with its declared and
// integrated lumens — and for an area light the pinned pixel's samples with core's closed form next
// to the estimate. Every number comes from core (polarSection, distributionMesh, luminousFlux,
// summarizeFlux, areaLightSamplePoints, shadeOneLight); this file only draws.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <imgui.h>

#include "app/i18n/labels.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/photometry_panels.hpp"
#include "app/ui/photometry_view.hpp"
#include "app/ui/spot_plot.hpp"
#include "app/views/inspection.hpp"
#include "app/views/light_plots.hpp"
#include "lightlab/photometry/polar_plot.hpp"

namespace lightlab::lab::ui {

namespace {
/// What the Light tab uses of the lab: the document (the scene's lights; the interpolation it edits),
/// the view state (the tab's C-plane, orbit and switches; what it drew, for the dump) and the
/// translator and fonts.
struct LightTabParts {
    LabState& state;
    ViewState& view;
    const Services& services;
};

constexpr double kDeg = std::numbers::pi / 180;
const ImU32 kPlaneColour[2] = {IM_COL32(255, 190, 70, 255), IM_COL32(110, 190, 255, 255)};
const ImU32 kGrid = IM_COL32(90, 90, 100, 255);
const ImU32 kGridText = IM_COL32(160, 160, 170, 255);

/// The ring step for a diagram whose largest value is `peak`: 1, 2, 2.5 or 5 times a power of ten,
/// three to five rings, the outermost as close above the peak as possible (so the curve fills the plot).
double ringStep(double peak) {
    if (!(peak > 0)) return 1;
    double best = 0, bestOuter = 0;
    const double p = std::pow(10.0, std::floor(std::log10(peak)));
    for (double scale : {p / 10, p})
        for (double m : {1.0, 2.0, 2.5, 5.0}) {
            const double step = m * scale;
            const double rings = std::ceil(peak / step - 1e-9);
            if (rings < 3 || rings > 5) continue;
            if (best == 0 || rings * step < bestOuter) {
                best = step;
                bestOuter = rings * step;
            }
        }
    return best > 0 ? best : peak / 4;
}

std::string candela(double v) {
    char buf[32];
    if (v >= 1000)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (v >= 10)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string planeName(double phi) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "C%g–C%g", std::fmod(phi, 360.0), std::fmod(phi + 180, 360.0));
    return buf;
}

/// The table's own directions on a section: filled where the section is one of the table's planes
/// (the mark is a table entry), hollow where the renderer interpolates between planes.
void drawTableMarks(ImDrawList* dl, LightTabParts& ctx, const GoniometricTable& table, double cPlaneDeg, ImVec2 c,
                    float scale, ImU32 colour) {
    for (const TableMark& m : tableMarks(table, lightFramePhiOfCPlane(cPlaneDeg))) {
        const PolarPoint p{m.angleDeg, m.intensity};
        const ImVec2 at(c.x + float(p.x()) * scale, c.y - float(p.y()) * scale);
        if (m.onTablePlane)
            dl->AddCircleFilled(at, 3.5f, colour, 8);
        else
            dl->AddCircle(at, 3.5f, colour, 8, 1.5f);
        dl->AddCircle(at, 4.5f, IM_COL32(0, 0, 0, 200), 8, 1.0f);
        ++ctx.view.overlays.tableMarksDrawn;
    }
}

/// The polar diagram: rings of equal intensity, spokes every 30° from the axis (0° points down),
/// the two sections on top. Returns the centre and the pixels of the largest intensity.
void drawPolar(LightTabParts& ctx, const GoniometricLight& light, ImVec2 origin, float side) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const auto& tr = ctx.services.tr;
    const PolarSection a = polarSection(light.table, lightFramePhiOfCPlane(ctx.view.photometry.planeDeg), 360);
    const PolarSection b = polarSection(light.table, lightFramePhiOfCPlane(ctx.view.photometry.planeDeg + 90), 360);
    const double peak = std::max({a.maxIntensity, b.maxIntensity, 1e-12});
    const ImVec2 c(origin.x + side / 2, origin.y + side / 2);
    const float radius = side / 2 - 16;
    // Rings at a round step, about four of them; the outermost covers the peak.
    const double step = ringStep(peak);
    const int rings = int(std::ceil(peak / step - 1e-9));
    const float scale = float(radius / (rings * step));
    dl->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(16, 16, 20, 255), 4);
    for (int k = 1; k <= rings; ++k) dl->AddCircle(c, float(k * step) * scale, kGrid, 64, 1.0f);
    // The legend's right edge (top left of the box): 180°'s label keeps right of it.
    float legendRight = origin.x + 6;
    for (int i = 0; i < 2; ++i)
        legendRight =
            std::max(legendRight,
                     origin.x + 26 + ImGui::CalcTextSize(planeName(ctx.view.photometry.planeDeg + 90 * i).c_str()).x);
    for (int deg = 0; deg < 360; deg += 30) {
        const float s = float(std::sin(deg * kDeg)), co = float(std::cos(deg * kDeg));
        const ImVec2 tip(c.x + s * radius, c.y + co * radius);  // 0° down the page, as on data sheets
        dl->AddLine(c, tip, kGrid, 1.0f);
        const int label = deg <= 180 ? deg : 360 - deg;
        if (deg % 90 == 0) {
            // Inside the box: 0° below the centre (left of the spoke: the unit sits bottom right), 180° above it,
            // 90° beside it (above the spoke).
            char buf[16];
            std::snprintf(buf, sizeof buf, "%d°", label);
            const float w = ImGui::CalcTextSize(buf).x;
            const ImVec2 at = deg == 0     ? ImVec2(tip.x - w - 3, tip.y - 2)
                              : deg == 180 ? ImVec2(std::max(tip.x + 3, legendRight + 6), tip.y - 12)
                              : deg == 90  ? ImVec2(tip.x - w, tip.y - 16)
                                           : ImVec2(tip.x, tip.y - 16);
            dl->AddText(at, kGridText, buf);
        }
    }
    // Ring labels along the 30° spoke to the lower right, where the curves of down-lights leave room.
    for (int k = rings; k >= 1; k -= 2) {  // every other ring from the outermost: labels need room
        const float r = float(k * step) * scale;
        dl->AddText(ImVec2(c.x + r * 0.5f + 2, c.y - r * 0.866f), kGridText, candela(k * step).c_str());
    }
    const bool candelaUnits = !light.sourceFile.empty();
    const char* unit = candelaUnits ? tr("photometry.unit_cd") : tr("photometry.unit_table");
    // Under the legend, top left: the bottom edge holds the 0° label, and a small box has no room beside it.
    dl->AddText(ImVec2(origin.x + 6, origin.y + 4 + 16 * 2), kGridText, unit);
    auto curve = [&](const PolarSection& s, ImU32 colour) {
        std::vector<ImVec2> pts;
        pts.reserve(s.points.size());
        for (const auto& p : s.points) pts.push_back(ImVec2(c.x + float(p.x()) * scale, c.y - float(p.y()) * scale));
        dl->AddPolyline(pts.data(), int(pts.size()), colour, 0, 2.0f);
    };
    curve(b, kPlaneColour[1]);
    curve(a, kPlaneColour[0]);
    ctx.view.overlays.tableMarksDrawn = 0;
    for (int i = 1; i >= 0; --i)
        drawTableMarks(dl, ctx, light.table, ctx.view.photometry.planeDeg + 90 * i, c, scale, kPlaneColour[i]);
    dl->AddCircleFilled(c, 3, IM_COL32(255, 255, 255, 255));
    // Legend: which curve is which plane pair.
    for (int i = 0; i < 2; ++i) {
        const ImVec2 at(origin.x + 6, origin.y + 4 + 16 * float(i));
        dl->AddLine(ImVec2(at.x, at.y + 7), ImVec2(at.x + 16, at.y + 7), kPlaneColour[i], 2.5f);
        dl->AddText(ImVec2(at.x + 20, at.y), kPlaneColour[i], planeName(ctx.view.photometry.planeDeg + 90 * i).c_str());
    }
    ctx.view.photometry.polarCentre = c;
    ctx.view.photometry.polarRadius = float(peak) * scale;
}

/// The photometric solid in its own small orthographic view: at first as the 3D view's camera sees
/// it (so it matches the light in the scene), turned by dragging.
void drawSolid(LightTabParts& ctx, const GoniometricLight& light, ImVec2 origin, float side) {
    PhotometryUi& ui = ctx.view.photometry;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton("##solid", ImVec2(side, side));
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        ui.yawDeg += 0.5 * d.x;
        ui.pitchDeg = std::clamp(ui.pitchDeg + 0.5 * d.y, -85.0, 85.0);
    }
    const bool hovered = ImGui::IsItemHovered();
    const Camera& cam = ctx.state.scene.camera;
    const Vec3 worldUp = normalizeOr(cam.up, Vec3(0, 1, 0));
    // Orbit: yaw about the camera's up, pitch about its right axis (as the 3D view's orbit).
    Vec3 forward = cam.forward();
    auto rotate = [](const Vec3& v, const Vec3& k, double angle) {
        return v * std::cos(angle) + glm::cross(k, v) * std::sin(angle) + k * glm::dot(k, v) * (1 - std::cos(angle));
    };
    forward = rotate(forward, worldUp, -ui.yawDeg * kDeg);
    const Vec3 right0 = normalizeOr(glm::cross(forward, worldUp), anyPerpendicular(forward));
    forward = normalizeOr(rotate(forward, right0, -ui.pitchDeg * kDeg), forward);
    const Vec3 right = normalizeOr(glm::cross(forward, worldUp), right0);
    const Vec3 up = glm::cross(right, forward);

    const DistributionMesh mesh = distributionMesh(light.table, 24, 48);
    const double peak = std::max(mesh.maxIntensity, 1e-12);
    // Fit what is seen (the projection's bounding box, centred), not the peak: a down-light's lobe
    // fills the view instead of its lower half. The light itself sits at c.
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (const Vec3& p : mesh.points) {
        const Vec3 w = lightFrameToWorld(light, p);
        x0 = std::min(x0, glm::dot(w, right));
        x1 = std::max(x1, glm::dot(w, right));
        y0 = std::min(y0, glm::dot(w, up));
        y1 = std::max(y1, glm::dot(w, up));
    }
    const double extent = std::max({x1 - x0, y1 - y0, 1e-12}) / 2;
    const float scale = float((side / 2 - 16) / extent);
    const ImVec2 c(origin.x + side / 2 - float((x0 + x1) / 2) * scale,
                   origin.y + side / 2 + float((y0 + y1) / 2) * scale);
    dl->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(16, 16, 20, 255), 4);
    struct P {
        ImVec2 s;
        double depth;
    };
    std::vector<P> pts(mesh.points.size());
    for (std::size_t k = 0; k < mesh.points.size(); ++k) {
        const Vec3 w = lightFrameToWorld(light, mesh.points[k]);
        pts[k] = {ImVec2(c.x + float(glm::dot(w, right)) * scale, c.y - float(glm::dot(w, up)) * scale),
                  glm::dot(w, forward) / peak};
    }
    auto segment = [&](int i0, int i1) {
        const double I = 0.5 * (mesh.intensity[std::size_t(i0)] + mesh.intensity[std::size_t(i1)]) / peak;
        if (I <= 1e-4) return;
        const double depth = 0.5 * (pts[std::size_t(i0)].depth + pts[std::size_t(i1)].depth);  // −1 near … +1 far
        const int alpha = int(std::clamp(200 - 90 * depth, 60.0, 255.0));
        const int level = int(120 + 135 * std::sqrt(I));
        dl->AddLine(pts[std::size_t(i0)].s, pts[std::size_t(i1)].s, IM_COL32(level, int(level * 0.8), 90, alpha), 1.0f);
    };
    for (int i = 0; i <= mesh.thetaSteps; ++i)
        for (int j = 0; j < mesh.phiSteps; ++j) segment(mesh.index(i, j), mesh.index(i, j + 1));
    for (int j = 0; j < mesh.phiSteps; j += 2)
        for (int i = 0; i < mesh.thetaSteps; ++i) segment(mesh.index(i, j), mesh.index(i + 1, j));
    // The light's frame: its axis (θ = 0) and the C0 and C90 directions, the planes of the diagram.
    auto axisArrow = [&](const Vec3& local, ImU32 colour, const char* label) {
        const Vec3 w = lightFrameToWorld(light, local) * (extent * 0.9);
        const ImVec2 tip(c.x + float(glm::dot(w, right)) * scale, c.y - float(glm::dot(w, up)) * scale);
        drawArrow(dl, c, tip, colour, 1.5f);
        drawLabel(dl, ImVec2(tip.x + 3, tip.y - 7), colour, label);
    };
    for (int i = 0; i < 2; ++i) {
        const double c = ui.planeDeg + 90 * i, phi = lightFramePhiOfCPlane(c) * kDeg;
        char label[24];
        std::snprintf(label, sizeof label, "C%g", c);  // (not "C" + string: GCC 12's -Wrestrict false positive)
        axisArrow(Vec3(std::cos(phi), std::sin(phi), 0), kPlaneColour[i], label);
    }
    axisArrow(Vec3(0, 0, 1), IM_COL32(255, 255, 255, 255), "θ=0");
    dl->AddCircleFilled(c, 3, IM_COL32(255, 255, 255, 255));
    const std::string caption =
        std::string(ctx.services.tr("photometry.solid")) + " · " + ctx.services.tr("photometry.solid_drag");
    // Wrapped within the box, its last line on the box's bottom edge (beside it are the controls).
    const float wrap = side - 8;
    const float captionHeight = ImGui::CalcTextSize(caption.c_str(), nullptr, false, wrap).y;
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(origin.x + 4, origin.y + side - captionHeight - 2),
                kGridText, caption.c_str(), nullptr, wrap);
    if (hovered) ImGui::SetTooltip("%s", ctx.services.tr("photometry.solid_tip"));
    ui.solidCentre = c;
}

void goniometricPart(LightTabParts& ctx, int index, ImVec2 size) {
    LabState& st = ctx.state;
    const auto& tr = ctx.services.tr;
    Light& light = st.scene.lights[std::size_t(index)];
    auto& g = std::get<GoniometricLight>(light.source);
    const float side = std::max(120.0f, std::min(size.y - 6, size.x * 0.3f));
    const ImVec2 start = ImGui::GetCursorScreenPos();
    drawPolar(ctx, g, start, side);
    drawSolid(ctx, g, ImVec2(start.x + side + 8, start.y), side);

    // The controls and facts, right of the pictures.
    ImGui::SetCursorScreenPos(ImVec2(start.x + 2 * side + 18, start.y));
    ImGui::BeginGroup();
    ImGui::PushItemWidth(std::max(80.0f, std::min(220.0f, size.x - 2 * side - 18 - 150)));
    // Which goniometric light.
    if (ImGui::BeginCombo(tr("photometry.light"), light.name.c_str())) {
        for (int j = 0; j < int(st.scene.lights.size()); ++j)
            if (std::holds_alternative<GoniometricLight>(st.scene.lights[std::size_t(j)].source) &&
                ImGui::Selectable((st.scene.lights[std::size_t(j)].name + "##pl" + std::to_string(j)).c_str(),
                                  j == index))
                st.selectedLight = j;
        for (int j = 0; j < int(st.scene.lights.size()); ++j)
            if (std::holds_alternative<AreaLight>(st.scene.lights[std::size_t(j)].source) &&
                ImGui::Selectable(
                    (st.scene.lights[std::size_t(j)].name + " (" + tr("light.area") + ")##pa" + std::to_string(j))
                        .c_str(),
                    false))
                st.selectedLight = j;
        ImGui::EndCombo();
    }
    // The interpolation between table entries, as the scene sets it (the same field as the editor's).
    int interp = int(g.table.interpolation);
    const char* names[] = {tr("photometry.nearest"), tr("photometry.bilinear"), tr("photometry.catmull_rom")};
    if (ImGui::Combo(tr("editor.interpolation"), &interp, names, 3)) {
        g.table.interpolation = TableInterpolation(interp);
        st.revisions.lightingChanged();
    }
    helpMarker(tr("photometry.interpolation_tip"));
    double plane = ctx.view.photometry.planeDeg;
    const double lo = 0, hi = 180;
    if (ImGui::SliderScalar(tr("photometry.plane"), ImGuiDataType_Double, &plane, &lo, &hi, "C%.0f°"))
        ctx.view.photometry.planeDeg = std::clamp(plane, lo, hi);
    helpMarker(tr("photometry.plane_tip"));
    ImGui::PopItemWidth();
    // The facts wrap within the column, at spaces only (so no number is split after its point).
    const float column = std::max(120.0f, size.x - 2 * side - 24);
    ImGui::Checkbox("##solid_in_view", &ctx.view.photometry.solidInView);
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    textWrappedAtSpaces(tr("photometry.solid_in_view"), column - ImGui::GetFrameHeight() - 4);

    const FluxFacts& f = fluxFacts(ctx.view.photometry, st.scene, index);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + column);
    if (!f.file.empty())
        textWrappedAtSpaces(format(tr("photometry.file"), {f.file}), column);
    else
        textWrappedAtSpaces(tr("photometry.inline_table"), column);
    if (!f.headline.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.headline.c_str());
    char buf[64];
    // An IES table holds candela, so its integral is in lumen; an inline table has units of its own.
    const bool candela = !g.sourceFile.empty();
    std::snprintf(buf, sizeof buf, candela ? "%.1f lm" : "%.4g", f.integratedLumens);
    textWrappedAtSpaces(format(tr("photometry.integrated"), {buf, lab::label(g.table.interpolation, tr)}), column);
    if (f.declaredLumens > 0) {
        char d[64], r[32];
        std::snprintf(d, sizeof d, "%.1f lm", f.declaredLumens);
        std::snprintf(r, sizeof r, "%.1f %%", 100 * f.integratedBilinear / f.declaredLumens);
        textWrappedAtSpaces(format(tr("photometry.declared"), {d, r}), column);
    } else if (!f.file.empty()) {
        textWrappedAtSpaces(tr("photometry.absolute"), column);
    }
    std::snprintf(buf, sizeof buf, "%.1f", f.peakCandela);
    char k[64];
    std::snprintf(k, sizeof k, "%.4g", double(g.intensity.g));
    textWrappedAtSpaces(format(tr(candela ? "photometry.peak" : "photometry.peak_table"), {buf, k}), column);
    if (!f.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", f.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndGroup();
}

void areaPart(LightTabParts& ctx, int index) {
    LabState& st = ctx.state;
    const auto& tr = ctx.services.tr;
    const Light& light = st.scene.lights[std::size_t(index)];
    const auto& a = std::get<AreaLight>(light.source);
    ImGui::Text("%s",
                format(tr("photometry.area_heading"), {light.name, lab::label(a.shape, tr),
                                                       lab::label(a.diffuseEstimator, tr), std::to_string(a.samples)})
                    .c_str());
    const Pin* pin = st.selected();
    if (!pin || !pin->hit.hit()) {
        ImGui::TextWrapped("%s", tr("photometry.area_pin"));
        return;
    }
    const auto p = surfacePointOf(st.scene, *pin);
    if (!p) return;
    const auto c = areaSampleCheck(st.scene, index, *p, eyeDirection(st.scene.camera, p->x));
    if (!c) {
        ImGui::TextWrapped("%s", tr("photometry.area_off"));
        return;
    }
    ImGui::TextWrapped(
        "%s", format(tr("photometry.area_samples"),
                     {std::to_string(pin->px), std::to_string(pin->py), std::to_string(c->samples.size()),
                      lab::label(c->estimator, tr), std::to_string(c->emitting), std::to_string(c->belowHorizon),
                      std::to_string(c->backOfLight + c->missed)})
                  .c_str());
    if (ImGui::BeginTable("##areacheck", 2, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
        auto row = [&](const char* label, const Color& v) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(label);
            ImGui::TableSetColumnIndex(1);
            ImGui::PushFont(ctx.services.fonts.mono);
            // 3 decimals as everywhere (app/i18n/i18n.hpp); the relative error below tells how far
            // apart the estimate and the closed form are where these digits agree.
            ImGui::TextUnformatted(vec3Text(v.r, v.g, v.b).c_str());
            ImGui::PopFont();
        };
        row(tr("values.diffuse_closed_form"), c->diffuseClosed);
        row(tr("values.diffuse_sampled"), c->diffuseSampled);
        row(tr("photometry.diffuse_shown"), c->diffuseShown);
        ImGui::EndTable();
    }
    char e[32];
    std::snprintf(e, sizeof e, "%.3g %%", 100 * c->relativeError);
    ImGui::TextWrapped("%s", format(tr("photometry.area_error"), {e}).c_str());
}

}  // namespace

void drawLightTab(LabState& state, ViewState& view, const Services& services, ImVec2 size) {
    LightTabParts ctx{state, view, services};
    const Scene& scene = ctx.state.scene;
    ctx.view.photometry.polarCentre.reset();
    ctx.view.photometry.solidCentre.reset();
    const int selected = ctx.state.selectedLight;
    const bool areaSelected = selected >= 0 && selected < int(scene.lights.size()) &&
                              std::holds_alternative<AreaLight>(scene.lights[std::size_t(selected)].source);
    const int g = shownGoniometricLight(scene, selected);
    const int a = shownAreaLight(scene, selected);
    const int spot = shownSpotLight(scene, selected);
    const bool spotSelected = spot >= 0 && spot == selected;
    ctx.view.overlays.spotPlot = SpotPlotDrawn{};
    if (spotSelected || (spot >= 0 && g < 0 && a < 0))
        drawSpotPart(ctx.state, ctx.view, ctx.services, spot, size);
    else if (!areaSelected && g >= 0)
        goniometricPart(ctx, g, size);
    else if (a >= 0)
        areaPart(ctx, a);
    else
        ImGui::TextWrapped("%s", ctx.services.tr("photometry.none"));
}

}  // namespace lightlab::lab::ui
