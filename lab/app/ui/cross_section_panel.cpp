// The 2D cross-section (the lecture's figures): the plane through the inspected point spanned by n and
// e (or n and l), the surface's curve, the vectors with their angles, the light and the eye as
// handles that can be dragged (moving the light or the camera in the scene), and the reflection
// lobe as a polar plot. Lobe values are core's (cross_section.cpp: sampleLobe).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/ui/draw_helpers.hpp"
#include "app/ui/legibility_flow.hpp"
#include "app/ui/panels.hpp"
#include "app/views/arrow_layout.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

namespace {
constexpr ImGuiWindowFlags kFixed = kFixedPanel;

/// What the cross-section uses of the lab: the document (the inspected point, the light, the plane;
/// a dragged handle moves the light or the camera), the view's switches (follow the mouse; the lobe
/// comparison, which it also switches), this frame's layout, handles and drag, and the translator.
struct CrossParts {
    LabState& state;
    ViewState& view;
    Interaction& interaction;
    const Services& services;
};

struct Canvas {
    ImVec2 origin;
    float scale;  // pixels per scene unit (unit vectors are `scale` long)
    ImVec2 at(const glm::dvec2& p) const {
        return ImVec2(origin.x + float(p.x) * scale, origin.y - float(p.y) * scale);
    }
    glm::dvec2 from(ImVec2 s) const { return {(s.x - origin.x) / scale, -(s.y - origin.y) / scale}; }
};

/// Move light j so that, seen from x, it lies in direction `l` (its distance from x is kept).
void placeLight(Light& light, const Point3& x, const Vec3& l, double distance) {
    if (std::holds_alternative<DirectionalLight>(light.source))
        setLightPositionOrDirection(light, l);
    else
        setLightPositionOrDirection(light, x + l * distance);
}
}  // namespace

namespace {
// The compared lobes: apart from the lobe's own colours (diffuse blue, specular pink, total yellow).
constexpr ImU32 kPhongLobe = IM_COL32(255, 140, 60, 255);
constexpr ImU32 kBlinnPhongLobe = IM_COL32(80, 230, 210, 255);

/// What every section of the cross-section needs this frame.
struct CrossPlot {
    const Pin* pin = nullptr;
    SurfacePointT<double> point;
    ShadeResult r;
    int light = 0;
    PlaneFrame frame;
    Canvas c;
    ImVec2 topLeft, size;
    /// What the plot's text covers so far: each later label is placed clear of it.
    std::vector<ScreenBox> taken;
    ImVec2 lightLabel, eyeLabel;  ///< where the handles' names go
    ScreenBox bounds() const { return {{topLeft.x, topLeft.y}, {topLeft.x + size.x, topLeft.y + size.y}}; }
};

ScreenBox textBox(ImVec2 at, const std::string& text, float wrap = -1.0f) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    return {{at.x - 2, at.y - 1}, {at.x + size.x + 2, at.y + size.y + 1}};
}

/// The first of the positions whose text box lies in the plot clear of everything placed so far
/// (then recorded as taken), or the first position when none is free.
ImVec2 placeLabel(CrossPlot& p, const std::vector<ImVec2>& candidates, const std::string& text) {
    std::vector<ScreenBox> boxes;
    for (const ImVec2 at : candidates) boxes.push_back(textBox(at, text));
    const int free = firstFreeBox(boxes, p.taken, p.bounds());
    const std::size_t i = free < 0 ? 0 : std::size_t(free);
    p.taken.push_back(boxes[i]);
    return candidates[i];
}

/// The arc from a to b at `radius`, its label outside the arc's middle (or further out, or beside it,
/// where that is taken).
void drawAngleArc(ImDrawList* dl, CrossPlot& p, const Canvas& c, glm::dvec2 a, glm::dvec2 b, float radius, ImU32 col,
                  const std::string& label) {
    if (glm::length(a) < 1e-6 || glm::length(b) < 1e-6) return;
    double t0 = std::atan2(a.y, a.x), t1 = std::atan2(b.y, b.x);
    double d = t1 - t0;
    while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    const int n = 24;
    ImVec2 pts[n + 1];
    for (int i = 0; i <= n; ++i) {
        const double t = t0 + d * i / n;
        pts[i] = ImVec2(c.origin.x + radius * float(std::cos(t)), c.origin.y - radius * float(std::sin(t)));
    }
    dl->AddPolyline(pts, n + 1, col, 0, 1.5f);
    const ImVec2 size = ImGui::CalcTextSize(label.c_str());
    std::vector<ImVec2> at;
    for (const double f : {0.5, 0.3, 0.7, 0.15, 0.85})
        for (const float out : {6.0f, 6.0f + size.y, 6.0f + 2 * size.y}) {
            const double tm = t0 + d * f;
            const float cx = c.origin.x + (radius + out + size.x / 2) * float(std::cos(tm));
            const float cy = c.origin.y - (radius + out + size.y / 2) * float(std::sin(tm));
            at.push_back(ImVec2(cx - size.x / 2, cy - size.y / 2));
        }
    // Where the arc is crowded, a corner of the plot (the label names its angle and has its colour).
    const ImVec2 tl = p.topLeft, br(p.topLeft.x + p.size.x, p.topLeft.y + p.size.y);
    for (float row = 0; row < 3; ++row) {
        const float dy = row * (size.y + 3);
        at.push_back(ImVec2(tl.x + 5, br.y - size.y - 4 - dy));
        at.push_back(ImVec2(br.x - size.x - 5, br.y - size.y - 4 - dy));
    }
    drawLabel(dl, placeLabel(p, at, label), col, label);
}

/// The plane and light selectors. Returns false when there is no light to show.
bool drawControls(CrossParts& ctx) {
    LabState& st = ctx.state;
    const Scene& scene = st.scene;
    int plane = int(st.plane);
    ImGui::SetNextItemWidth(110);
    const char* planes[] = {ctx.services.tr("cross.plane_ne"), ctx.services.tr("cross.plane_nl")};
    if (ImGui::Combo("##plane", &plane, planes, 2)) st.plane = CrossSectionPlane(plane);
    if (!scene.lights.empty()) {
        st.selectedLight = std::clamp(st.selectedLight, 0, int(scene.lights.size()) - 1);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(150);
        if (ImGui::BeginCombo("##light", scene.lights[std::size_t(st.selectedLight)].name.c_str())) {
            for (int j = 0; j < int(scene.lights.size()); ++j)
                if (ImGui::Selectable((scene.lights[std::size_t(j)].name + "##l" + std::to_string(j)).c_str(),
                                      j == st.selectedLight))
                    st.selectedLight = j;
            ImGui::EndCombo();
        }
        // The checkbox goes to the next line where the panel is too narrow for it beside the combos.
        const float checkbox = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                               ImGui::CalcTextSize(ctx.services.tr("cross.all_lights")).x;
        ImGui::SameLine();
        if (ImGui::GetCursorPosX() + checkbox > ImGui::GetWindowContentRegionMax().x) ImGui::NewLine();
        ImGui::Checkbox(ctx.services.tr("cross.all_lights"), &st.lobeAllLights);
        if (scene.model != LightingModel::Lambert) {
            const float compare = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                                  ImGui::CalcTextSize(ctx.services.tr("cross.compare_lobes")).x;
            ImGui::SameLine();
            if (ImGui::GetCursorPosX() + compare > ImGui::GetWindowContentRegionMax().x) ImGui::NewLine();
            ImGui::Checkbox(ctx.services.tr("cross.compare_lobes"), &ctx.view.overlays.lobeComparison);
        }
    }
    ImGui::SameLine();
    if (ImGui::GetCursorPosX() + ImGui::CalcTextSize("(?)").x > ImGui::GetWindowContentRegionMax().x) {
        ImGui::NewLine();
        ImGui::Dummy(ImVec2(0, 0));  // helpMarker goes on the same line as the item before it: this one
    }
    helpMarker(ctx.services.tr("cross.help"));
    if (scene.lights.empty()) {
        ImGui::TextWrapped("%s", ctx.services.tr("cross.no_lights"));
        return false;
    }
    return true;
}

void drawSurface(ImDrawList* dl, const CrossParts& ctx, const CrossPlot& p) {
    const Shape& shape = ctx.state.scene.objects[std::size_t(p.pin->hit.object)].shape;
    for (const auto& run : surfaceCurve(shape, p.frame, 2.2)) {
        std::vector<ImVec2> pts;
        for (const auto& q : run) pts.push_back(p.c.at(q));
        dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(170, 170, 170, 255), 0, 2.0f);
    }
}

/// The reflection lobe (polar plot): distance from x = what the surface sends in that direction.
/// 2° steps: smooth enough for exponents into the hundreds, and few enough lines for llvmpipe.
void drawLobe(ImDrawList* dl, const CrossParts& ctx, const CrossPlot& p) {
    const LabState& st = ctx.state;
    const auto lobe = sampleLobe(st.scene, p.point, p.frame, st.lobeAllLights ? -1 : p.light, 91);
    double peak = 0;
    for (const auto& s : lobe) peak = std::max(peak, s.total());
    if (peak <= 0) return;
    const double k = 0.95 / peak;
    auto curve = [&](auto value, ImU32 col, float thickness) {
        std::vector<ImVec2> pts;
        for (const auto& s : lobe) pts.push_back(p.c.at(toPlane(p.frame, s.direction) * (k * value(s))));
        dl->AddPolyline(pts.data(), int(pts.size()), col, 0, thickness);
    };
    curve([](const LobeSample& s) { return s.diffuse; }, diffuseLobeColor(), 1.5f);
    curve([](const LobeSample& s) { return s.specular; }, specularLobeColor(), 1.5f);
    curve([](const LobeSample& s) { return s.total(); }, totalLobeColor(), 2.5f);
}

/// Phong's (r·e)^p and Blinn-Phong's (n·h)^q, q = 4p, specular lobes on one common scale: where they
/// agree and where (grazing light) the Blinn-Phong lobe is stretched. Their names are in the legend
/// under the plot, which has room for them at every panel size.
void drawLobeComparison(ImDrawList* dl, const LobeComparison& cmp, const CrossPlot& p) {
    double peak = 0;
    for (const auto* lobe : {&cmp.phong, &cmp.blinnPhong})
        for (const auto& s : *lobe) peak = std::max(peak, s.specular);
    if (peak <= 0) return;
    const double k = 0.95 / peak;
    auto curve = [&](const std::vector<LobeSample>& lobe, ImU32 col) {
        std::vector<ImVec2> pts;
        for (const auto& s : lobe) pts.push_back(p.c.at(toPlane(p.frame, s.direction) * (k * s.specular)));
        dl->AddPolyline(pts.data(), int(pts.size()), col, 0, 2.0f);
    };
    curve(cmp.phong, kPhongLobe);
    curve(cmp.blinnPhong, kBlinnPhongLobe);
}

/// Vectors (in-plane parts; dashed when they leave the plane by more than 3°) and the angles φ and Θ.
void drawVectorsAndAngles(ImDrawList* dl, const CrossParts& ctx, CrossPlot& p) {
    const auto& r = p.r;
    const LightTermsT<double>& t = r.lights[std::size_t(p.light)];
    const auto steps = currentSteps(ctx.state, ctx.view, ctx.services.tr);
    const Step* step = inspectingHover(ctx.state, ctx.view) ? nullptr : currentStep(ctx.state, steps);
    const Canvas& c = p.c;
    // The labels laid out together, beside their heads and clear of the other text
    // (app/views/arrow_layout.hpp); the arrows keep their full length here, as the angles need.
    struct Label {
        ImVec2 tip;
        VectorTag tag;
        std::string text;
    };
    std::vector<Label> labels;
    auto vector = [&](const Vec3& v, VectorTag tag, const std::string& label, bool forLight) {
        const glm::dvec2 q = toPlane(p.frame, v);
        const bool lit = step && step->vector == tag && (!forLight || step->light < 0 || step->light == p.light);
        const ImVec2 tip = c.at(q);
        if (lit) dl->AddLine(c.origin, tip, IM_COL32(255, 255, 255, 70), 9);
        if (std::abs(outOfPlane(p.frame, v)) > std::sin(3 * std::numbers::pi / 180)) {
            // Leaves the plane: dashed, with only the head solid.
            drawDashedLine(dl, c.origin, tip, vectorColor(tag), lit ? 4.0f : 2.0f);
            drawArrow(dl, ImVec2(c.origin.x + (tip.x - c.origin.x) * 0.85f, c.origin.y + (tip.y - c.origin.y) * 0.85f),
                      tip, vectorColor(tag), lit ? 4.0f : 2.0f);
        } else {
            drawArrow(dl, c.origin, tip, vectorColor(tag), lit ? 4.0f : 2.0f);
        }
        labels.push_back({tip, tag, label});
    };
    const bool front = t.nDotL > 0;
    vector(r.n, VectorTag::N, "n", false);
    vector(r.e, VectorTag::E, "e", false);
    vector(t.l, VectorTag::L, "l", true);
    if (front) {
        vector(t.r, VectorTag::R, "r", true);
        vector(t.h, VectorTag::H, "h", true);
    }
    std::vector<ScreenArrow> screen;
    for (const Label& l : labels) {
        const ImVec2 size = ImGui::CalcTextSize(l.text.c_str());
        screen.push_back({{c.origin.x, c.origin.y}, {l.tip.x, l.tip.y}, {size.x, size.y}});
    }
    ArrowLayoutRules rules;
    rules.parallelDeg = 0;  // no shortening: in the plot the lengths are the vectors' in-plane parts
    rules.ringRadius = 6;
    const auto placed = layoutArrows(screen, rules, {p.taken, true, p.bounds()});
    for (std::size_t k = 0; k < labels.size(); ++k) {
        drawLabel(dl, ImVec2(placed[k].labelMin.x, placed[k].labelMin.y), vectorColor(labels[k].tag), labels[k].text);
        p.taken.push_back({{placed[k].labelMin.x - 2, placed[k].labelMin.y - 1},
                           {placed[k].labelMax.x + 2, placed[k].labelMax.y + 1}});
        p.taken.push_back({{labels[k].tip.x - 4, labels[k].tip.y - 4}, {labels[k].tip.x + 4, labels[k].tip.y + 4}});
    }
    // Angles, from core's vectors.
    drawAngleArc(dl, p, c, toPlane(p.frame, r.n), toPlane(p.frame, t.l), c.scale * 0.28f, vectorColor(VectorTag::L),
                 "φ=" + degreesText(phiDegrees(r, t)));
    if (front && r.model == LightingModel::Phong)
        drawAngleArc(dl, p, c, toPlane(p.frame, t.r), toPlane(p.frame, r.e), c.scale * 0.42f, vectorColor(VectorTag::R),
                     "Θ=" + degreesText(thetaDegrees(r, t)));
    else if (front && r.model == LightingModel::BlinnPhong)
        drawAngleArc(dl, p, c, toPlane(p.frame, r.n), toPlane(p.frame, t.h), c.scale * 0.42f, vectorColor(VectorTag::H),
                     "θ/2=" + degreesText(thetaDegrees(r, t)));
}

ImVec2 lightHandleAt(const CrossPlot& p) {
    const LightTermsT<double>& t = p.r.lights[std::size_t(p.light)];
    return p.c.at(glm::normalize(toPlane(p.frame, t.l) + glm::dvec2(1e-12)) * 1.25);
}
ImVec2 eyeHandleAt(const CrossPlot& p) {
    return p.c.at(glm::normalize(toPlane(p.frame, p.r.e) + glm::dvec2(1e-12)) * 1.25);
}

/// The handles' discs and names, before the vectors' labels are placed: to the right of each handle,
/// else to its left, above or below.
void placeHandleLabels(const CrossParts& ctx, CrossPlot& p) {
    const ImVec2 handles[2] = {lightHandleAt(p), eyeHandleAt(p)};
    for (const ImVec2 h : handles) p.taken.push_back({{h.x - 11, h.y - 11}, {h.x + 11, h.y + 11}});
    const std::string names[2] = {ctx.state.scene.lights[std::size_t(p.light)].name, ctx.services.tr("cross.eye")};
    ImVec2* out[2] = {&p.lightLabel, &p.eyeLabel};
    for (int i = 0; i < 2; ++i) {
        const ImVec2 h = handles[i], size = ImGui::CalcTextSize(names[i].c_str());
        *out[i] = placeLabel(p,
                             {ImVec2(h.x + 13, h.y - size.y / 2), ImVec2(h.x - 13 - size.x, h.y - size.y / 2),
                              ImVec2(h.x - size.x / 2, h.y - 13 - size.y), ImVec2(h.x - size.x / 2, h.y + 13)},
                             names[i]);
    }
}

/// Handles: the light and the eye, at 1.25 units along l and e.
void drawHandles(ImDrawList* dl, CrossParts& ctx, const CrossPlot& p) {
    const Scene& scene = ctx.state.scene;
    const ImVec2 lightHandle = lightHandleAt(p);
    const ImVec2 eyeHandle = eyeHandleAt(p);
    ctx.interaction.crossLightHandle = lightHandle;
    ctx.interaction.crossEyeHandle = eyeHandle;
    ctx.interaction.crossOrigin = p.c.origin;
    dl->AddCircleFilled(lightHandle, 9, lightGizmoColor(scene.lights[std::size_t(p.light)]));
    dl->AddCircle(lightHandle, 10, IM_COL32(0, 0, 0, 255), 0, 1.5f);
    drawLabel(dl, p.lightLabel, IM_COL32(255, 255, 255, 255), scene.lights[std::size_t(p.light)].name);
    dl->AddCircleFilled(eyeHandle, 8, vectorColor(VectorTag::E));
    dl->AddCircleFilled(eyeHandle, 3, IM_COL32(0, 0, 0, 255));
    drawLabel(dl, p.eyeLabel, IM_COL32(255, 255, 255, 255), ctx.services.tr("cross.eye"));
    dl->AddCircleFilled(p.c.origin, 3.5f, IM_COL32(255, 255, 255, 255));
}

/// Which vector leaves the plane (e in the n-l plane, l in the n-e plane) and by how much; empty when
/// none does. Said in the legend under the plot, where it takes none of the plot's room.
std::string outOfPlaneNote(const CrossParts& ctx, const CrossPlot& p) {
    const LightTermsT<double>& t = p.r.lights[std::size_t(p.light)];
    std::string out;
    for (const auto& [v, name] : {std::pair<Vec3, const char*>{t.l, "l"}, std::pair<Vec3, const char*>{p.r.e, "e"}}) {
        const double o = std::abs(outOfPlane(p.frame, v));
        if (o <= std::sin(3 * std::numbers::pi / 180)) continue;
        out += (out.empty() ? "" : " · ") +
               format(ctx.services.tr("cross.out_of_plane"),
                      {name, degreesText(std::asin(std::min(o, 1.0)) * 180 / std::numbers::pi)});
    }
    return out;
}

/// Dragging the handles moves the light or the camera in the scene.
void handleDrag(CrossParts& ctx, const CrossPlot& p) {
    LabState& st = ctx.state;
    Scene& scene = st.scene;
    const LightTermsT<double>& t = p.r.lights[std::size_t(p.light)];
    ImGui::SetCursorScreenPos(p.topLeft);
    ImGui::InvisibleButton("##crosscanvas", p.size);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    auto near = [&](const std::optional<ImVec2>& q) {
        return q && (q->x - mouse.x) * (q->x - mouse.x) + (q->y - mouse.y) * (q->y - mouse.y) < 14 * 14;
    };
    if (ImGui::IsItemActivated()) {
        ctx.interaction.crossDrag.frame = p.frame;
        if (near(ctx.interaction.crossLightHandle)) {
            ctx.interaction.crossDrag.kind = CrossSectionDrag::Kind::Light;
            ctx.interaction.crossDrag.out = outOfPlane(p.frame, t.l);
            ctx.interaction.crossDrag.distance = std::isfinite(t.distance) ? t.distance : 1.0;
        } else if (near(ctx.interaction.crossEyeHandle)) {
            ctx.interaction.crossDrag.kind = CrossSectionDrag::Kind::Eye;
            ctx.interaction.crossDrag.out = outOfPlane(p.frame, p.r.e);
            const Point3 anchor = scene.camera.viewer == ViewerMode::Infinite ? scene.camera.target : p.r.x;
            ctx.interaction.crossDrag.distance = glm::length(scene.camera.position - anchor);
        }
    }
    if (ImGui::IsItemActive() && ctx.interaction.crossDrag.kind != CrossSectionDrag::Kind::None) {
        const glm::dvec2 d = p.c.from(mouse);
        if (glm::length(d) > 0.05) {
            const Vec3 dir = fromPlane(ctx.interaction.crossDrag.frame, d, ctx.interaction.crossDrag.out);
            if (ctx.interaction.crossDrag.kind == CrossSectionDrag::Kind::Light) {
                placeLight(scene.lights[std::size_t(p.light)], p.r.x, dir, ctx.interaction.crossDrag.distance);
                st.revisions.lightingChanged();
            } else {
                const Point3 anchor = scene.camera.viewer == ViewerMode::Infinite ? scene.camera.target : p.r.x;
                scene.camera.position = anchor + dir * ctx.interaction.crossDrag.distance;
                st.revisions.geometryChanged();
            }
        }
    }
    if (ImGui::IsItemDeactivated()) ctx.interaction.crossDrag.kind = CrossSectionDrag::Kind::None;
}

}  // namespace

void drawCrossSection(LabState& state, ViewState& view, Interaction& interaction, const Services& services) {
    CrossParts ctx{state, view, interaction, services};
    const Rect& area = ctx.interaction.layout.crossSection;
    if (area.size.x <= 0) return;
    LabState& st = ctx.state;
    const Scene& scene = st.scene;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    // The title names the pixel, in the words the steps and values tabs use (the same pixel in every
    // panel); in the title it takes none of the plot's height.
    const std::string caption = inspectedCaption(ctx.state, ctx.view, ctx.services.tr);
    const std::string title =
        std::string(ctx.services.tr("panel.cross_section")) + (caption.empty() ? "" : " · " + caption);
    ImGui::Begin((title + "###cross").c_str(), nullptr, kFixed | ImGuiWindowFlags_NoScrollbar);

    ctx.interaction.crossLightHandle.reset();
    ctx.interaction.crossEyeHandle.reset();
    ctx.interaction.crossOrigin.reset();
    CrossPlot p;
    p.pin = ctx.interaction.crossDrag.kind != CrossSectionDrag::Kind::None ? st.selected()
                                                                           : inspectedPin(ctx.state, ctx.view);
    const auto point = p.pin ? surfacePointOf(scene, *p.pin) : std::nullopt;
    if (!point) {
        ImGui::TextWrapped("%s", ctx.services.tr("cross.nothing"));
        ImGui::End();
        return;
    }
    p.point = *point;
    p.r = shadeExplained(scene, *point);
    if (!drawControls(ctx)) {
        ImGui::End();
        return;
    }
    p.light = st.selectedLight;
    const LightTermsT<double>& t = p.r.lights[std::size_t(p.light)];

    // The plane (frozen while a handle is dragged).
    const Vec3 along = st.plane == CrossSectionPlane::NormalEye ? p.r.e : t.l;
    p.frame = ctx.interaction.crossDrag.kind != CrossSectionDrag::Kind::None ? ctx.interaction.crossDrag.frame
                                                                             : makePlaneFrame(p.r.x, p.r.n, along);
    const ImVec2 avail(std::max(40.0f, ImGui::GetContentRegionAvail().x), ImGui::GetContentRegionAvail().y);
    p.topLeft = ImGui::GetCursorScreenPos();
    const bool comparing = ctx.view.overlays.lobeComparison && scene.model != LightingModel::Lambert;
    // The lobe's legend and note flow onto more lines where the panel is narrow.
    const std::vector<LegendEntry> legend = {{diffuseLobeColor(), ctx.services.tr("cross.lobe_diffuse")},
                                             {specularLobeColor(), ctx.services.tr("cross.lobe_specular")},
                                             {totalLobeColor(), ctx.services.tr("cross.lobe_total")}};
    std::optional<LobeComparison> lobes;
    std::string phongName, blinnPhongName;  // the legend keeps pointers to them
    std::vector<LegendEntry> entries = legend;
    if (comparing) {
        lobes = compareLobes(scene, p.point, p.frame, st.lobeAllLights ? -1 : p.light, 91);
        phongName = format(ctx.services.tr("cross.lobe_phong"), {numShort(lobes->p)});
        blinnPhongName = format(ctx.services.tr("cross.lobe_blinn_phong"), {numShort(lobes->q)});
        entries.push_back({kPhongLobe, phongName.c_str()});
        entries.push_back({kBlinnPhongLobe, blinnPhongName.c_str()});
    }
    const LegendLook look{16, 1.5f, 0.5f, 18, 2, 12};
    const char* note = ctx.services.tr(comparing ? "cross.compare_note" : "cross.lobe_note");
    // Where the note would leave the plot too little height (1024×768), it moves into a (?) tooltip.
    constexpr float kSmallestPlot = 180;
    const std::string planeNote = outOfPlaneNote(ctx, p);
    const std::string fullNote = planeNote.empty() ? std::string(note) : planeNote + " · " + note;
    const bool noteInTooltip = avail.y - flowingLegendHeight(entries, fullNote.c_str(), avail.x, look) < kSmallestPlot;
    const std::string shownNote = noteInTooltip ? planeNote : fullNote;
    const char* legendNote = shownNote.empty() ? nullptr : shownNote.c_str();
    const float legendHeight = flowingLegendHeight(entries, legendNote, avail.x, look);
    // The (?) takes a line of its own under the legend.
    const float markerHeight = noteInTooltip ? ImGui::GetTextLineHeightWithSpacing() : 0.0f;
    p.size = ImVec2(avail.x, std::max(60.0f, avail.y - legendHeight - markerHeight));
    p.c = Canvas{ImVec2(std::floor(p.topLeft.x + avail.x * 0.5f), std::floor(p.topLeft.y + p.size.y * 0.70f)),
                 std::min(avail.x * 0.30f, p.size.y * 0.46f)};

    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(p.topLeft, ImVec2(p.topLeft.x + p.size.x, p.topLeft.y + p.size.y), true);
    // The plot's many line segments without anti-aliasing fringes: a third of the triangles.
    const ImDrawListFlags savedFlags = dl->Flags;
    dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
    dl->AddRect(p.topLeft, ImVec2(p.topLeft.x + p.size.x, p.topLeft.y + p.size.y), IM_COL32(45, 45, 52, 255));
    drawSurface(dl, ctx, p);
    drawLobe(dl, ctx, p);
    if (lobes) drawLobeComparison(dl, *lobes, p);
    placeHandleLabels(ctx, p);
    drawVectorsAndAngles(dl, ctx, p);
    drawHandles(dl, ctx, p);
    dl->Flags = savedFlags;
    dl->PopClipRect();

    handleDrag(ctx, p);
    drawFlowingLegend(entries, legendNote, avail.x, look);
    if (noteInTooltip) helpMarker(note);
    ImGui::End();
}

}  // namespace lightlab::lab::ui
