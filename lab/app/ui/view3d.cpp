// The 3D view: core's image of the scene, the vectors n, e, l, r, h at the hovered and pinned points,
// light gizmos that can be dragged, numbered pins, and an orbit/zoom camera.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/legibility_flow.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/photometry_panels.hpp"
#include "app/ui/view3d_overlays.hpp"
#include "app/views/arrow_layout.hpp"
#include "app/views/inspection.hpp"
#include "app/views/legibility.hpp"
#include "app/views/view_camera.hpp"

namespace lightlab::lab::ui {

namespace {

constexpr float kGizmoPickRadius = 12.0f;
constexpr float kClickSlop = 4.0f;
/// How far from a pin or a light's marker other drawing keeps (the legibility measure's radius and a pixel).
constexpr float kMarkClearance = kMarkRadius + 1;

std::vector<Gizmo> gizmoPositions(const AppContext& ctx) {
    std::vector<Gizmo> g;
    for (int i = 0; i < int(ctx.state.scene.lights.size()); ++i)
        if (auto gz = gizmoOnScreen(ctx, i)) g.push_back(*gz);
    return g;
}

int gizmoUnder(const std::vector<Gizmo>& gizmos, ImVec2 mouse, float scale) {
    int best = -1;
    float bestD = kGizmoPickRadius * kGizmoPickRadius * scale * scale;
    for (const auto& g : gizmos) {
        const float dx = g.at.x - mouse.x, dy = g.at.y - mouse.y;
        if (dx * dx + dy * dy <= bestD) {
            bestD = dx * dx + dy * dy;
            best = g.light;
        }
    }
    return best;
}

ScreenBox boxAround(ImVec2 c, float radius) { return {{c.x - radius, c.y - radius}, {c.x + radius, c.y + radius}}; }

/// Where a light's name goes: beside its marker (inward of an edge marker), moved inside the image
/// so that it is not cut at the image's edge.
ImVec2 gizmoLabelAt(const Gizmo& g, const std::string& name, const Rect& img, float s) {
    const ImVec2 size = ImGui::CalcTextSize(name.c_str());
    // An edge marker's name lies inward of it, its near side clear of the marker whatever the type's size.
    const float reach = 14 * s + 0.5f * (std::abs(g.outward.x) * size.x + std::abs(g.outward.y) * size.y);
    ImVec2 at = g.offscreen
                    ? ImVec2(g.at.x - g.outward.x * reach - size.x / 2, g.at.y - g.outward.y * reach - size.y / 2)
                    : ImVec2(g.at.x + 12 * s, g.at.y - 18 * s);
    at.x = std::clamp(at.x, img.min.x + 3, std::max(img.min.x + 3, img.max().x - size.x - 3));
    at.y = std::clamp(at.y, img.min.y + 2, std::max(img.min.y + 2, img.max().y - size.y - 2));
    // A name pushed back over its own marker goes to the marker's other side.
    const float ring = 10 * s;
    if (at.x < g.at.x + ring && at.x + size.x > g.at.x - ring && at.y < g.at.y + ring && at.y + size.y > g.at.y - ring)
        at.x = g.at.x - 12 * s - size.x;
    return at;
}

std::string pinLabel(int index);
/// Every light's name, in the lights' order: each at gizmoLabelAt, or a line above or below that
/// where an earlier name or another marker is in the way (lights close together on the screen).
std::vector<ImVec2> gizmoLabelPositions(const AppContext& ctx, const std::vector<Gizmo>& gizmos) {
    const float s = ctx.drawingScale();
    const Rect& img = ctx.view.image;
    const ScreenBox bounds{{img.min.x, img.min.y}, {img.max().x, img.max().y}};
    std::vector<ScreenBox> taken;
    for (const auto& g : gizmos) taken.push_back(boxAround(g.at, 10 * s + kMarkClearance));
    std::vector<ImVec2> out;
    for (const auto& g : gizmos) {
        const std::string& name = ctx.state.scene.lights[std::size_t(g.light)].name;
        const ImVec2 size = ImGui::CalcTextSize(name.c_str()), at = gizmoLabelAt(g, name, img, s);
        std::vector<ScreenBox> candidates;
        for (const float line : {0.0f, -1.0f, 1.0f, -2.0f, 2.0f}) {
            const glm::vec2 c(at.x, at.y + line * (size.y + 3));
            candidates.push_back({c - glm::vec2(2, 1), c + glm::vec2(size.x + 2, size.y + 1)});
        }
        // Its own marker is not in the way of its own name.
        std::vector<ScreenBox> others;
        for (std::size_t k = 0; k < taken.size(); ++k)
            if (k != out.size()) others.push_back(taken[k]);
        const int free = firstFreeBox(candidates, others, bounds);
        const ScreenBox& chosen = candidates[std::size_t(std::max(free, 0))];
        out.push_back(ImVec2(chosen.min.x + 2, chosen.min.y + 1));
        taken.push_back(chosen);
    }
    return out;
}

std::optional<ImVec2> pinOnScreen(const AppContext& ctx, const Pin& pin) {
    const Scene& scene = ctx.state.scene;
    return pin.hit.hit() ? projectToScreen(scene.camera, pin.hit.position, ctx.view)
                         : std::optional<ImVec2>(screenOfScenePixel(scene, ctx.view.image, pin.px, pin.py));
}

/// Everything in the 3D view that an overlay or a label must keep clear of: every light's marker and
/// name, every pin and its number.
std::vector<ScreenBox> marksAndNames(const AppContext& ctx, const std::vector<Gizmo>& gizmos) {
    std::vector<ScreenBox> taken;
    const float s = ctx.drawingScale();
    const std::vector<ImVec2> names = gizmoLabelPositions(ctx, gizmos);
    for (std::size_t k = 0; k < gizmos.size(); ++k) {
        const Gizmo& g = gizmos[k];
        taken.push_back(boxAround(g.at, 10 * s + kMarkClearance));
        const ImVec2 at = names[k];
        const ImVec2 size = ImGui::CalcTextSize(ctx.state.scene.lights[std::size_t(g.light)].name.c_str());
        taken.push_back({{at.x - 2, at.y - 1}, {at.x + size.x + 2, at.y + size.y + 1}});
    }
    for (int i = 0; i < int(ctx.state.pins.size()); ++i) {
        const auto at = pinOnScreen(ctx, ctx.state.pins[std::size_t(i)]);
        if (!at) continue;
        taken.push_back(boxAround(*at, 9 * s + kMarkClearance));
        const ImVec2 size = ImGui::CalcTextSize(pinLabel(i).c_str());
        taken.push_back(
            {{at->x + 8 * s - 2, at->y + 2 * s - 1}, {at->x + 8 * s + 2 + size.x, at->y + 2 * s + 1 + size.y}});
    }
    return taken;
}

void drawGizmos(ImDrawList* dl, const AppContext& ctx, const std::vector<Gizmo>& gizmos) {
    const Scene& scene = ctx.state.scene;
    const float zs = ctx.drawingScale();
    const std::vector<ImVec2> names = gizmoLabelPositions(ctx, gizmos);
    for (std::size_t gi = 0; gi < gizmos.size(); ++gi) {
        const Gizmo& g = gizmos[gi];
        const Light& light = scene.lights[std::size_t(g.light)];
        const ImU32 col = light.enabled ? lightGizmoColor(light) : IM_COL32(90, 90, 90, 255);
        const bool selected =
            g.light == ctx.state.selectedLight || (ctx.drag.kind == ViewDrag::Kind::Light && ctx.drag.light == g.light);
        if (g.offscreen) {
            const ImVec2 o = g.outward, side(-o.y, o.x);
            dl->AddTriangleFilled(ImVec2(g.at.x + o.x * 10 * zs, g.at.y + o.y * 10 * zs),
                                  ImVec2(g.at.x + side.x * 7 * zs, g.at.y + side.y * 7 * zs),
                                  ImVec2(g.at.x - side.x * 7 * zs, g.at.y - side.y * 7 * zs), col);
            dl->AddCircle(g.at, 6 * zs, selected ? highlightColor() : IM_COL32(0, 0, 0, 255), 0, 1.5f * zs);
            drawLabel(dl, names[gi], IM_COL32(235, 235, 235, 255), light.name);
            continue;
        }
        if (auto* d = std::get_if<DirectionalLight>(&light.source)) {
            // A sun: rays around a disc, and an arrow the way the light travels (−l).
            for (int k = 0; k < 8; ++k) {
                const float a = float(k) * std::numbers::pi_v<float> / 4.0f;
                dl->AddLine(ImVec2(g.at.x + 9 * zs * std::cos(a), g.at.y + 9 * zs * std::sin(a)),
                            ImVec2(g.at.x + 14 * zs * std::cos(a), g.at.y + 14 * zs * std::sin(a)), col, 2 * zs);
            }
            const Point3 anchor = gizmoAnchor(scene.camera, light);
            if (auto tip = projectToScreen(
                    scene.camera, anchor - d->direction * (0.5 * glm::length(anchor - scene.camera.target)), ctx.view))
                drawArrow(dl, g.at, *tip, col, 1.5f * zs, zs);
        } else if (auto* s = std::get_if<SpotLight>(&light.source)) {
            const double len = arrowWorldLength(scene.camera, s->position) * 1.5;
            if (auto tip = projectToScreen(scene.camera, s->position + s->axis * len, ctx.view))
                drawArrow(dl, g.at, *tip, col, 1.5f * zs, zs);
        } else if (auto* gl = std::get_if<GoniometricLight>(&light.source)) {
            const double len = arrowWorldLength(scene.camera, gl->position) * 1.2;
            if (auto tip = projectToScreen(scene.camera, gl->position + gl->axis * len, ctx.view))
                drawArrow(dl, g.at, *tip, col, 1.5f * zs, zs);
        } else if (auto* a = std::get_if<AreaLight>(&light.source)) {
            // The light's outline: its corners, or for a disk a polygon of 32 points on its rim.
            std::vector<Point3> outline = a->corners();
            if (outline.empty()) {
                Vec3 t1, t2;
                a->tangents(t1, t2);
                for (int k = 0; k < 32; ++k) {
                    const double phi = 2 * std::numbers::pi * k / 32;
                    outline.push_back(a->center + (t1 * std::cos(phi) + t2 * std::sin(phi)) * a->radius);
                }
            }
            std::vector<ImVec2> pts;
            for (const auto& corner : outline)
                if (auto p = projectToScreen(scene.camera, corner, ctx.view)) pts.push_back(*p);
            if (pts.size() == outline.size() && pts.size() >= 3)
                dl->AddPolyline(pts.data(), int(pts.size()), col, ImDrawFlags_Closed, 2 * zs);
            // The front side's normal.
            const double len = arrowWorldLength(scene.camera, a->center);
            if (auto tip = projectToScreen(scene.camera, a->center + a->normal() * len, ctx.view))
                drawArrow(dl, g.at, *tip, col, 1.5f * zs, zs);
        }
        dl->AddCircleFilled(g.at, 7 * zs, col);
        dl->AddCircle(g.at, (selected ? 10.0f : 8.0f) * zs, selected ? highlightColor() : IM_COL32(0, 0, 0, 255), 0,
                      (selected ? 2.5f : 1.5f) * zs);
        drawLabel(dl, names[gi], IM_COL32(235, 235, 235, 255), light.name);
    }
}

/// n, e and per light l, r, h at a shaded point; the step's vector thicker. Every label beside its
/// arrowhead and drawn after all arrows, so no head covers a label (app/views/arrow_layout.hpp).
/// `drawn`: where the labels went, or nullptr.
void drawPointArrows(ImDrawList* dl, const AppContext& ctx, const ShadeResult& r, const Step* step, float alpha,
                     const ArrowSurroundings& around, std::vector<DrawnLabel>* drawn) {
    const Scene& scene = ctx.state.scene;
    const auto origin = projectToScreen(scene.camera, r.x, ctx.view);
    if (!origin) return;
    const double len = arrowWorldLength(scene.camera, r.x) * double(ctx.overlays.arrowScale);
    struct Item {
        ImVec2 tip;
        VectorTag tag;
        int light;
        std::string label;
        float a;
    };
    std::vector<Item> items;
    auto arrow = [&](const Vec3& v, VectorTag tag, int light, const std::string& label, float a) {
        if (const auto tip = projectToScreen(scene.camera, r.x + v * len, ctx.view))
            items.push_back({*tip, tag, light, label, a});
    };
    // The order is the priority: of two nearly parallel arrows the later one is drawn shorter.
    arrow(r.n, VectorTag::N, -1, "n", 1.0f);
    arrow(r.e, VectorTag::E, -1, "e", 1.0f);
    const bool many = r.lights.size() > 3;
    for (const auto& t : r.lights) {
        const int j = t.lightIndex;
        if (t.skipped() == SkipReason::LightDisabled) continue;
        const std::string suffix = r.lights.size() > 1 ? std::to_string(j + 1) : "";
        const bool front = t.nDotL > 0;
        arrow(t.l, VectorTag::L, j, "l" + suffix, front ? 1.0f : 0.45f);
        if (many && j != ctx.state.selectedLight && !(step && step->light == j)) continue;
        if (r.model != LightingModel::Lambert) {
            arrow(t.r, VectorTag::R, j, "r" + suffix, front ? (r.model == LightingModel::Phong ? 1.0f : 0.55f) : 0.3f);
            arrow(t.h, VectorTag::H, j, "h" + suffix,
                  front ? (r.model == LightingModel::BlinnPhong ? 1.0f : 0.55f) : 0.3f);
        }
    }
    std::vector<ScreenArrow> screen;
    for (const auto& it : items) {
        const ImVec2 size = ImGui::CalcTextSize(it.label.c_str());
        screen.push_back({{origin->x, origin->y}, {it.tip.x, it.tip.y}, {size.x, size.y}});
    }
    const float s = ctx.drawingScale();
    ArrowLayoutRules rules;
    rules.gap *= s;
    rules.ringRadius *= s;
    const auto placed = layoutArrows(screen, rules, around);
    for (std::size_t k = items.size(); k-- > 0;) {  // the first (n) on top
        const Item& it = items[k];
        const ImVec2 tip(placed[k].tip.x, placed[k].tip.y);
        const bool lit = step && step->vector == it.tag && (step->light < 0 || it.light < 0 || step->light == it.light);
        if (lit) dl->AddLine(*origin, tip, IM_COL32(255, 255, 255, 70), 9.0f * s);
        drawArrow(dl, *origin, tip, vectorColor(it.tag, it.a * alpha), (lit ? 4.0f : 2.0f) * s, s);
    }
    dl->AddCircleFilled(*origin, 3.5f * s, IM_COL32(255, 255, 255, int(255 * alpha)));
    for (std::size_t k = 0; k < items.size(); ++k) {
        drawVectorLabel(dl, ImVec2(placed[k].labelMin.x, placed[k].labelMin.y), vectorColor(items[k].tag),
                        items[k].label);
        if (drawn) drawn->push_back({items[k].label, placed[k].tip, placed[k].labelMin, placed[k].labelMax});
    }
}

/// The screen rectangle the pinned point's arrows cover (their full length, before any shortening).
std::optional<ScreenBox> arrowsExtent(const AppContext& ctx, const ShadeResult& r) {
    const Scene& scene = ctx.state.scene;
    const auto origin = projectToScreen(scene.camera, r.x, ctx.view);
    if (!origin) return std::nullopt;
    const double len = arrowWorldLength(scene.camera, r.x) * double(ctx.overlays.arrowScale);
    const float ring = 12 * ctx.drawingScale(), head = 4 * ctx.drawingScale();
    ScreenBox box{{origin->x - ring, origin->y - ring}, {origin->x + ring, origin->y + ring}};
    auto add = [&](const Vec3& v) {
        if (const auto tip = projectToScreen(scene.camera, r.x + v * len, ctx.view)) {
            box.min = glm::min(box.min, glm::vec2(tip->x - head, tip->y - head));
            box.max = glm::max(box.max, glm::vec2(tip->x + head, tip->y + head));
        }
    };
    add(r.n);
    add(r.e);
    for (const auto& t : r.lights) {
        add(t.l);
        if (r.model != LightingModel::Lambert) {
            add(t.r);
            add(t.h);
        }
    }
    return box;
}

std::string pinLabel(int index) {
    std::string s = "#";
    s += std::to_string(index + 1);
    return s;
}

void drawPins(ImDrawList* dl, const AppContext& ctx) {
    for (int i = 0; i < int(ctx.state.pins.size()); ++i) {
        const std::optional<ImVec2> at = pinOnScreen(ctx, ctx.state.pins[std::size_t(i)]);
        if (!at) continue;
        const bool selected = i == ctx.state.selectedPin;
        const float s = ctx.drawingScale();
        dl->AddCircle(*at, (selected ? 9.0f : 7.0f) * s, selected ? highlightColor() : IM_COL32(255, 255, 255, 230), 0,
                      2.0f * s);
        drawLabel(dl, ImVec2(at->x + 8 * s, at->y + 2 * s), selected ? highlightColor() : IM_COL32(255, 255, 255, 230),
                  pinLabel(i));
    }
}

void handleMouse(AppContext& ctx, const Rect& img, const std::vector<Gizmo>& gizmos, bool hovered) {
    LabState& st = ctx.state;
    Scene& scene = st.scene;
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    auto renderCoords = [&](ImVec2 s) {
        return std::make_pair(double(s.x - img.min.x) * ctx.view.renderWidth / img.size.x,
                              double(s.y - img.min.y) * ctx.view.renderHeight / img.size.y);
    };
    if (hovered && ctx.drag.kind == ViewDrag::Kind::None) {
        if (auto p = scenePixelAt(scene, img, mouse)) {
            Pin hover{p->first, p->second, tracePixel(scene, p->first, p->second, scene.width, scene.height)};
            if (hover.hit.hit()) st.hover = hover;
        }
    }
    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const int g = gizmoUnder(gizmos, mouse, ctx.drawingScale());
        ctx.drag.kind = g >= 0 ? ViewDrag::Kind::Light : ViewDrag::Kind::Pending;
        ctx.drag.light = g;
        ctx.drag.start = ctx.drag.last = mouse;
        ctx.drag.addPin = io.KeyShift || io.KeyCtrl;
        if (g >= 0) st.selectedLight = g;
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (ctx.drag.kind == ViewDrag::Kind::Pending) {
            const float dx = mouse.x - ctx.drag.start.x, dy = mouse.y - ctx.drag.start.y;
            if (dx * dx + dy * dy > kClickSlop * kClickSlop) ctx.drag.kind = ViewDrag::Kind::Orbit;
        }
        if (ctx.drag.kind == ViewDrag::Kind::Light && (mouse.x != ctx.drag.last.x || mouse.y != ctx.drag.last.y)) {
            const auto [fx, fy] = renderCoords(mouse);
            dragLightToPixel(scene, ctx.drag.light, fx, fy, ctx.view.renderWidth, ctx.view.renderHeight);
            st.revisions.lightingChanged();
        } else if (ctx.drag.kind == ViewDrag::Kind::Orbit &&
                   (mouse.x != ctx.drag.last.x || mouse.y != ctx.drag.last.y)) {
            orbitCamera(scene.camera, 0.4 * (mouse.x - ctx.drag.last.x), 0.4 * (mouse.y - ctx.drag.last.y));
            st.revisions.geometryChanged();
        }
        ctx.drag.last = mouse;
    }
    if (ImGui::IsItemDeactivated()) {
        if (ctx.drag.kind == ViewDrag::Kind::Pending) {
            if (auto p = scenePixelAt(scene, img, ctx.drag.start)) pinPixel(st, p->first, p->second, ctx.drag.addPin);
        }
        ctx.drag.kind = ViewDrag::Kind::None;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        // Right click removes the pin nearest the mouse.
        int best = -1;
        float bestD = 14 * 14;
        for (int i = 0; i < int(st.pins.size()); ++i) {
            const Pin& pin = st.pins[std::size_t(i)];
            auto at = pin.hit.hit() ? projectToScreen(scene.camera, pin.hit.position, ctx.view)
                                    : std::optional<ImVec2>(screenOfScenePixel(scene, img, pin.px, pin.py));
            if (!at) continue;
            const float d = (at->x - mouse.x) * (at->x - mouse.x) + (at->y - mouse.y) * (at->y - mouse.y);
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        if (best >= 0) {
            st.pins.erase(st.pins.begin() + best);
            st.selectedPin = st.pins.empty() ? -1 : std::min(st.selectedPin, int(st.pins.size()) - 1);
            st.step = 0;
        }
    }
    if (hovered && io.MouseWheel != 0) {
        zoomCamera(scene.camera, std::pow(0.87, double(io.MouseWheel)));
        st.revisions.geometryChanged();
    }
}

std::vector<LegendEntry> legendEntries(const AppContext& ctx) {
    const auto& tr = ctx.tr;
    return {{vectorColor(VectorTag::N), tr("legend.n")},
            {vectorColor(VectorTag::E), tr("legend.e")},
            {vectorColor(VectorTag::L), tr("legend.l")},
            {vectorColor(VectorTag::R), tr("legend.r")},
            {vectorColor(VectorTag::H), tr("legend.h")}};
}

}  // namespace

void drawView3D(AppContext& ctx, const Rect& area) {
    LabState& st = ctx.state;
    Scene& scene = st.scene;
    const bool presentation = st.presentation;
    // The legend and the mouse hints flow onto more lines where the view is narrow; the overlay
    // switches take one line below them.
    const float legendWidth = area.size.x - 12;
    const float legendHeight =
        presentation ? 0.0f
                     : flowingLegendHeight(legendEntries(ctx), ctx.tr("view3d.hints"), legendWidth, {}) + 2 +
                           ImGui::GetFrameHeightWithSpacing() + globalSwitchExtraHeight(ctx, legendWidth);
    const Rect imageArea{area.min, {area.size.x, std::max(16.0f, area.size.y - legendHeight)}};
    const Rect img = fitImage(imageArea, scene.width, scene.height);
    ctx.view = {img, int(img.size.x), int(img.size.y)};

    ManagedImage& m = ctx.images.request(
        "main", sceneRequest(ctx.state, ctx, ctx.view.renderWidth, ctx.view.renderHeight, Term::Total, true), 0);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (!drawGlobalView(ctx, img)) {  // with the switch on, the image beyond the local model (global_lab.cpp)
        if (m.texture.valid())
            dl->AddImage(m.texture.id(), img.min, img.max());
        else
            dl->AddRectFilled(img.min, img.max(), IM_COL32(20, 20, 24, 255));
    }

    ImGui::SetCursorScreenPos(img.min);
    ImGui::InvisibleButton("##view3d", img.size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    ImGui::SetItemAllowOverlap();  // the error banner's button above the image still gets clicks
    const bool hovered = ImGui::IsItemHovered();
    const auto gizmos = gizmoPositions(ctx);
    handleMouse(ctx, img, gizmos, hovered);

    dl->PushClipRect(img.min, img.max(), true);
    const auto steps = currentSteps(ctx);
    const Step* step = currentStep(ctx, steps);
    ctx.overlays.pinLabels.clear();
    {
        const float s = ctx.drawingScale();
        DrawingSizes& d = ctx.overlays.drawing;
        d.scale = s;
        d.arrowWidth = 2 * s;
        d.arrowhead = arrowheadLength(2 * s, s);
        d.handleRadius = 7 * s;
        d.pinRing = 7 * s;
        d.labelPx = ImGui::GetFontSize();
    }
    ctx.overlays.fieldArrowsDrawn = 0;
    ctx.overlays.insetDrawn = false;
    if (ctx.overlays.vectorField) drawVectorField(dl, ctx);
    std::optional<ShadeResult> pinned;
    if (const Pin* pin = st.selected()) pinned = inspectPin(scene, *pin);
    // The overlays go where they cover nothing: first the marks and names, then the inset in a corner
    // clear of them and of the pinned point's arrows, then the arrows' labels clear of all that, then
    // the local model's note in what is left (docs/lab.md#layout-and-legibility).
    std::vector<ScreenBox> taken = marksAndNames(ctx, gizmos);
    const std::optional<ScreenBox> arrows = pinned && st.showArrows ? arrowsExtent(ctx, *pinned) : std::nullopt;
    std::optional<ScreenBox> inset;
    if (ctx.overlays.inset && pinned) {
        std::vector<ScreenBox> around = taken;
        if (arrows) around.push_back(*arrows);
        inset = pinInsetBox(img, imageArea, around);
        if (inset) taken.push_back(*inset);
    }
    ArrowSurroundings surroundings{taken, true, {{img.min.x, img.min.y}, {img.max().x, img.max().y}}};
    if (st.showArrows) {
        if (pinned)
            drawPointArrows(dl, ctx, *pinned, step, ctx.inspectingHover() ? 0.6f : 1.0f, surroundings,
                            &ctx.overlays.pinLabels);
        if (st.hover && ctx.followMouse) {
            if (auto r = inspectPin(scene, *st.hover))
                drawPointArrows(dl, ctx, *r, nullptr, 1.0f, surroundings, nullptr);
        }
    }
    drawPhotometryOverlays(dl, ctx);  // area-light samples of the pin, the goniometric solid
    // Inside the picture the inset lies under the lights' markers (drawn next); beside it, outside
    // the picture's clip rectangle, after that is popped.
    const bool insetInside = inset && inset->min.x >= img.min.x && inset->max.x <= img.max().x;
    if (insetInside) drawPinInset(dl, ctx, *pinned, *inset);
    if (arrows) taken.push_back(*arrows);
    for (const DrawnLabel& l : ctx.overlays.pinLabels) taken.push_back({l.min, l.max});
    drawGlobalCaption(ctx, img, taken);
    drawLocalModelNote(dl, ctx, step, img, taken);
    drawPins(dl, ctx);
    drawGizmos(dl, ctx, gizmos);  // above the inset and the note: a light there can still be seen and grabbed
    // What the image is right now: a preview while moving, refining when still.
    if (!m.image.refined() && m.image.width() > 0) {
        const std::string note = format(ctx.tr("view3d.preview"),
                                        {std::to_string(m.image.previewScale()),
                                         std::to_string(100 * m.image.refinedRows() / std::max(1, m.image.height()))});
        drawLabel(dl, ImVec2(img.min.x + 6, img.max().y - 22), IM_COL32(255, 230, 150, 255), note);
    }
    if (st.falseColour)
        drawLabel(dl, ImVec2(img.min.x + 6, img.min.y + 6), IM_COL32(255, 150, 150, 255),
                  ctx.tr("view3d.false_colour_legend"), img.size.x - 12);
    dl->PopClipRect();
    if (inset && !insetInside) drawPinInset(dl, ctx, *pinned, *inset);

    if (!presentation) {
        ImGui::SetCursorScreenPos(ImVec2(area.min.x + 6, imageArea.max().y + 2));
        drawFlowingLegend(legendEntries(ctx), ctx.tr("view3d.hints"), legendWidth, {});
        ImGui::SetCursorPosX(ImGui::GetCursorPosX() + 6);
        drawOverlaySwitches(ctx);
        drawGlobalSwitch(ctx, legendWidth);
    }
}

}  // namespace lightlab::lab::ui
