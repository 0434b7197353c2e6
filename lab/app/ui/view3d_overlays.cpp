// The 3D view's vector field and side inset (docs/lab.md#vector-fields-and-the-side-inset). The
// vectors are core's (vector_field.cpp, the pin's ShadeResult); this file only projects and draws.
#include "app/ui/view3d_overlays.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/ui/draw_helpers.hpp"
#include "app/views/arrow_layout.hpp"
#include "app/views/inset_view.hpp"
#include "app/views/vector_field.hpp"

namespace lightlab::lab::ui {

double arrowWorldLength(const Camera& camera, const Point3& x) {
    if (camera.projection == Projection::Orthographic) return 0.16 * camera.orthoHeight;
    const double depth = std::max(1e-3, glm::dot(x - camera.position, camera.forward()));
    return 0.16 * 2.0 * depth * std::tan(camera.fovDeg * std::numbers::pi / 360.0);
}

void drawVectorField(ImDrawList* dl, AppContext& ctx) {
    const Scene& scene = ctx.state.scene;
    if (scene.lights.empty()) return;
    const int light = std::clamp(ctx.state.selectedLight, 0, int(scene.lights.size()) - 1);
    const VectorField field = sampleVectorField(scene, light, ctx.overlays.fieldColumns, ctx.overlays.fieldRows);
    // Shorter than the pin's arrows, so that neighbouring points' arrows do not cross.
    const double share = 0.4 * double(ctx.overlays.arrowScale);
    const float scale = ctx.drawingScale();
    int drawn = 0;
    for (const FieldPoint& p : field.points) {
        const auto origin = projectToScreen(scene.camera, p.x, ctx.view);
        if (!origin) continue;
        const double len = arrowWorldLength(scene.camera, p.x) * share;
        auto arrow = [&](const Vec3& v, VectorTag tag, float alpha) {
            if (const auto tip = projectToScreen(scene.camera, p.x + v * len, ctx.view)) {
                drawArrow(dl, *origin, *tip, vectorColor(tag, alpha), 1.5f * scale, scale);
                ++drawn;
            }
        };
        const float a = p.front ? 1.0f : 0.4f;
        arrow(p.l, VectorTag::L, a);
        arrow(p.e, VectorTag::E, 1.0f);
        if (scene.model != LightingModel::Lambert) arrow(p.h, VectorTag::H, a);
        if (ctx.overlays.fieldShowsR && scene.model != LightingModel::Lambert) arrow(p.r, VectorTag::R, a);
        dl->AddCircleFilled(*origin, 2.0f, IM_COL32(255, 255, 255, 220));
    }
    ctx.overlays.fieldArrowsDrawn = drawn;
}

namespace {
/// The tangent plane's disc around x as an ellipse, so the side view shows where the surface is.
/// Point k of `count` on the tangent disc (radius 0.8 about the point, perpendicular to n).
Vec3 tangentDiscPoint(const Vec3& n, int k, int count) {
    const Vec3 t1 = anyPerpendicular(n), t2 = glm::cross(n, t1);
    const double phi = 2 * std::numbers::pi * k / count;
    return (t1 * std::cos(phi) + t2 * std::sin(phi)) * 0.8;
}

void drawTangentDisc(ImDrawList* dl, const InsetView& view, const Vec3& n, ImVec2 c, float scale) {
    ImVec2 pts[33];
    for (int k = 0; k <= 32; ++k) {
        const glm::dvec2 p = projectInset(view, tangentDiscPoint(n, k, 32));
        pts[k] = ImVec2(c.x + float(p.x) * scale, c.y - float(p.y) * scale);
    }
    dl->AddConvexPolyFilled(pts, 32, IM_COL32(150, 150, 150, 60));
    dl->AddPolyline(pts, 33, IM_COL32(170, 170, 170, 200), 0, 1.5f);
}
}  // namespace

std::optional<ScreenBox> pinInsetBox(const Rect& image, const Rect& view, const std::vector<ScreenBox>& taken) {
    // Smaller than this its vectors' labels cannot lie apart.
    const float smallest = std::max(60.0f, 5 * ImGui::GetTextLineHeight());
    const float side = std::floor(std::min(image.size.x, image.size.y) * 0.3f);
    if (side >= smallest) {
        const ScreenBox within{{image.min.x, image.min.y}, {image.max().x, image.max().y}};
        const auto corners = cornerBoxes(within, {side, side}, 8, {0, 0},
                                         {Corner::TopRight, Corner::TopLeft, Corner::BottomRight, Corner::BottomLeft});
        const int free = firstFreeBox(corners, taken, within);
        if (free >= 0) return corners[std::size_t(free)];
    }
    // Beside the picture, level with its top, as large as the margin allows (up to the picture's
    // height, half the view's and 260 px).
    constexpr float kGap = 8;
    const float right = view.max().x - image.max().x - 2 * kGap, left = image.min.x - view.min.x - 2 * kGap;
    const float besideSide = std::floor(std::min({std::max(right, left), image.size.y, view.size.y * 0.5f, 260.0f}));
    if (besideSide < smallest) return std::nullopt;
    const float x = right >= left ? image.max().x + kGap : image.min.x - kGap - besideSide;
    return ScreenBox{{x, image.min.y}, {x + besideSide, image.min.y + besideSide}};
}

void drawPinInset(ImDrawList* dl, AppContext& ctx, const ShadeResult& r, const ScreenBox& box) {
    ViewOverlays& ov = ctx.overlays;
    const ImVec2 min(box.min.x, box.min.y), max(box.max.x, box.max.y);
    const float side = max.x - min.x;
    dl->AddRectFilled(min, max, IM_COL32(12, 12, 16, 225), 4);
    dl->AddRect(min, max, IM_COL32(120, 120, 130, 255), 4);
    const InsetView view = insetView(ctx.state.scene.camera, ov.insetYawDeg, ov.insetPitchDeg);
    // The caption at the bottom (wrapped to the inset's width), the vectors in the square above it,
    // short enough that their labels stay inside.
    // Where the caption does not fit on one line (presentation mode's type at 1024×768), it is left
    // out: the inset's tooltip says the same, and wrapped it would leave the vectors no room.
    const char* caption = ctx.tr("view3d.inset_caption");
    const bool withCaption = ImGui::CalcTextSize(caption).x <= side - 10;
    const float captionHeight = withCaption ? ImGui::GetTextLineHeight() : 0.0f;
    const float labelReach = ImGui::GetTextLineHeight() + 4;  // a label beside a head (layoutArrows keeps it inside)
    const float above = side - captionHeight - 8;

    struct Item {
        Vec3 v;
        VectorTag tag;
        std::string label;
    };
    std::vector<Item> items = {{r.n, VectorTag::N, "n"}, {r.e, VectorTag::E, "e"}};
    const int light = r.lights.empty() ? -1 : std::clamp(ctx.state.selectedLight, 0, int(r.lights.size()) - 1);
    if (light >= 0) {
        const auto& t = r.lights[std::size_t(light)];
        items.push_back({t.l, VectorTag::L, "l"});
        if (r.model != LightingModel::Lambert) {
            items.push_back({t.r, VectorTag::R, "r"});
            items.push_back({t.h, VectorTag::H, "h"});
        }
    }
    // The picture fitted into the square: what it spans (the point, the vectors' tips, the tangent
    // disc of radius 0.8) scaled to the room left inside the labels' reach and centred there, so the
    // vectors are as long as the inset allows wherever they point.
    glm::dvec2 lo(0), hi(0);
    auto span = [&](const glm::dvec2& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (const auto& it : items) span(projectInset(view, it.v));
    for (int k = 0; k < 16; ++k) span(projectInset(view, tangentDiscPoint(r.n, k, 16)));
    const float roomX = side - 2 * labelReach, roomY = above - 2 * labelReach;
    const float scale = std::max(
        8.0f, std::min(roomX / float(std::max(hi.x - lo.x, 1e-3)), roomY / float(std::max(hi.y - lo.y, 1e-3))));
    const ImVec2 c(std::floor(min.x + labelReach + (roomX - float(hi.x - lo.x) * scale) / 2 - float(lo.x) * scale),
                   std::floor(min.y + labelReach + (roomY - float(hi.y - lo.y) * scale) / 2 + float(hi.y) * scale));
    drawTangentDisc(dl, view, r.n, c, scale);
    std::vector<ScreenArrow> screen;
    for (const auto& it : items) {
        const glm::dvec2 p = projectInset(view, it.v);
        const ImVec2 size = ImGui::CalcTextSize(it.label.c_str());
        screen.push_back({{c.x, c.y}, {c.x + float(p.x) * scale, c.y - float(p.y) * scale}, {size.x, size.y}});
    }
    ArrowLayoutRules rules;
    rules.ringRadius = 6;
    const ScreenBox inside{{min.x + 2, min.y + 2}, {max.x - 2, max.y - captionHeight - 6}};
    const ScreenBox captionBox{{min.x, max.y - captionHeight - 6}, {max.x, max.y}};
    const auto placed = layoutArrows(screen, rules, {{captionBox}, true, inside});
    dl->PushClipRect(min, max, true);
    for (std::size_t k = items.size(); k-- > 0;) {
        // Away from the inset's viewer: fainter, so the picture reads in depth.
        const bool away = glm::dot(items[k].v, view.forward) > 0.2;
        drawArrow(dl, c, ImVec2(placed[k].tip.x, placed[k].tip.y), vectorColor(items[k].tag, away ? 0.6f : 1.0f),
                  2.0f * ctx.drawingScale(), ctx.drawingScale());
    }
    dl->AddCircleFilled(c, 3, IM_COL32(255, 255, 255, 255));
    for (std::size_t k = 0; k < items.size(); ++k)
        drawVectorLabel(dl, ImVec2(placed[k].labelMin.x, placed[k].labelMin.y), vectorColor(items[k].tag),
                        items[k].label);
    if (withCaption) drawLabel(dl, ImVec2(min.x + 5, max.y - captionHeight - 4), IM_COL32(200, 200, 200, 255), caption);
    dl->PopClipRect();

    // Its own orbit: dragging inside turns the inset's view only.
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    ImGui::SetCursorScreenPos(min);
    ImGui::InvisibleButton("##inset", ImVec2(side, side));
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        ov.insetYawDeg = std::remainder(ov.insetYawDeg + 0.5 * d.x, 360.0);
        ov.insetPitchDeg = std::clamp(ov.insetPitchDeg + 0.5 * d.y, -85.0, 85.0);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ctx.tr("view3d.inset_tip"));
    ImGui::SetCursorScreenPos(cursor);
    ov.insetDrawn = true;
    ov.insetMin = {min.x, min.y};
    ov.insetMax = {max.x, max.y};
}

void drawLocalModelNote(ImDrawList* dl, AppContext& ctx, const Step* step, const Rect& image,
                        const std::vector<ScreenBox>& taken) {
    const Scene& scene = ctx.state.scene;
    const Pin* pin = ctx.state.selected();
    const bool onPlane = pin && pin->hit.hit() && pin->hit.object < int(scene.objects.size()) &&
                         std::holds_alternative<Plane>(scene.objects[std::size_t(pin->hit.object)].shape);
    ctx.overlays.localModelNote = ((step && step->id == "ambient") || onPlane) && !ctx.state.falseColour;
    if (!ctx.overlays.localModelNote) return;
    const ScreenBox bounds{{image.min.x, image.min.y}, {image.max().x, image.max().y}};
    // The four corners for a box of this size (its plate reaches 2 px beyond the text).
    auto corners = [&](ImVec2 size) {
        return cornerBoxes(bounds, {size.x, size.y}, 6, {3, 2},
                           {Corner::TopLeft, Corner::BottomLeft, Corner::TopRight, Corner::BottomRight});
    };
    const char* text = ctx.tr("view3d.local_model");
    // In student mode its banner takes the image's top and the image is the student's to compare with
    // core's: the note keeps to its folded line there.
    const bool folding = ctx.student.on();
    for (const float width : {460.0f, 340.0f, 240.0f}) {
        if (folding) break;
        const float w = std::min(width, image.size.x - 12);
        const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, w);
        const auto c = corners(size);
        if (const int i = firstFreeBox(c, taken, bounds); i >= 0) {
            drawLabel(dl, ImVec2(c[std::size_t(i)].min.x + 3, c[std::size_t(i)].min.y + 2),
                      IM_COL32(235, 235, 200, 255), text, w);
            ctx.overlays.localModelFolded = false;
            return;
        }
    }
    // Nowhere free for the whole note: one short line, the note as its tooltip.
    ctx.overlays.localModelFolded = true;
    const char* folded = ctx.tr("view3d.local_model_folded");
    const ImVec2 size = ImGui::CalcTextSize(folded);
    const auto c = corners(size);
    const int i = firstFreeBox(c, taken, bounds);
    if (i < 0) return;
    const ImVec2 at(c[std::size_t(i)].min.x + 3, c[std::size_t(i)].min.y + 2);
    drawLabel(dl, at, IM_COL32(235, 235, 200, 255), folded);
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (mouse.x >= at.x && mouse.y >= at.y && mouse.x < at.x + size.x && mouse.y < at.y + size.y)
        ImGui::SetTooltip("%s", text);
}

namespace {
constexpr float kSwitchGap = 10, kSliderWidth = 90, kAfterSwitches = 14;  // pixels
}  // namespace

void drawOverlaySwitches(AppContext& ctx) {
    ViewOverlays& ov = ctx.overlays;
    ImGui::Checkbox(ctx.tr("view3d.vector_field"), &ov.vectorField);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ctx.tr("view3d.vector_field_tip"));
    ImGui::SameLine(0, kSwitchGap);
    ImGui::Checkbox(ctx.tr("view3d.inset"), &ov.inset);
    ImGui::SameLine(0, kSwitchGap);
    ImGui::SetNextItemWidth(kSliderWidth);
    ImGui::SliderFloat(ctx.tr("view3d.arrow_length"), &ov.arrowScale, 0.4f, 3.0f, "×%.1f");
    ImGui::SameLine(0, kAfterSwitches);
}

float overlaySwitchesWidth(const AppContext& ctx) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float box = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x;  // a checkbox's square and gap
    return 2 * box + ImGui::CalcTextSize(ctx.tr("view3d.vector_field")).x +
           ImGui::CalcTextSize(ctx.tr("view3d.inset")).x + 2 * kSwitchGap + kSliderWidth + style.ItemInnerSpacing.x +
           ImGui::CalcTextSize(ctx.tr("view3d.arrow_length")).x + kAfterSwitches;
}

}  // namespace lightlab::lab::ui
