#include "app/ui/draw_helpers.hpp"

#include <algorithm>
#include <cmath>

#include "app/views/steps.hpp"
#include "app/views/view_camera.hpp"

namespace lightlab::lab::ui {

void drawArrow(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 color, float thickness, float scale) {
    dl->AddLine(a, b, color, thickness);
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len < 1) return;
    const float ux = dx / len, uy = dy / len;
    const float head = std::min(len * 0.35f, arrowheadLength(thickness, scale));
    const ImVec2 p1(b.x - ux * head + uy * head * 0.5f, b.y - uy * head - ux * head * 0.5f);
    const ImVec2 p2(b.x - ux * head - uy * head * 0.5f, b.y - uy * head + ux * head * 0.5f);
    dl->AddTriangleFilled(b, p1, p2, color);
}

void drawDashedLine(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 color, float thickness, float dash) {
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len < 1) return;
    for (float s = 0; s < len; s += 2 * dash) {
        const float e = std::min(len, s + dash);
        dl->AddLine(ImVec2(a.x + dx * s / len, a.y + dy * s / len), ImVec2(a.x + dx * e / len, a.y + dy * e / len),
                    color, thickness);
    }
}

void drawLabel(ImDrawList* dl, ImVec2 at, ImU32 color, const std::string& text, float wrapWidth) {
    // A dark plate behind the text keeps it readable on any image (one quad, cheaper under llvmpipe
    // than an outline of shifted copies).
    const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrapWidth > 0 ? wrapWidth : -1.0f);
    dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1), IM_COL32(0, 0, 0, 150),
                      2);
    dl->AddText(nullptr, 0, at, color, text.c_str(), nullptr, wrapWidth);
}

void drawVectorLabel(ImDrawList* dl, ImVec2 at, ImU32 color, const std::string& text) {
    // An opaque dark plate, not an outline of shifted copies: it reads on any image just as well, is
    // one quad instead of eight more runs of glyphs under llvmpipe, and leaves one text item for the
    // legibility measure (docs/lab.md#layout-and-legibility) instead of nine that lie on each other.
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1), IM_COL32(0, 0, 0, 215),
                      2);
    dl->AddText(at, color | IM_COL32_A_MASK, text.c_str());
}

std::optional<ImVec2> projectToScreen(const Camera& camera, const Point3& p, const ViewGeometry& view) {
    double px = 0, py = 0;
    if (!view.valid() || !camera.projectToPixel(p, view.renderWidth, view.renderHeight, px, py)) return std::nullopt;
    return ImVec2(view.image.min.x + float(px * view.image.size.x / view.renderWidth),
                  view.image.min.y + float(py * view.image.size.y / view.renderHeight));
}

std::optional<std::pair<int, int>> scenePixelAt(const Scene& scene, const Rect& image, ImVec2 s) {
    if (!image.contains(s) || image.size.x <= 0 || image.size.y <= 0) return std::nullopt;
    const int px = std::clamp(int((s.x - image.min.x) / image.size.x * float(scene.width)), 0, scene.width - 1);
    const int py = std::clamp(int((s.y - image.min.y) / image.size.y * float(scene.height)), 0, scene.height - 1);
    return std::make_pair(px, py);
}

ImVec2 screenOfScenePixel(const Scene& scene, const Rect& image, double px, double py) {
    return ImVec2(image.min.x + float((px + 0.5) / scene.width * image.size.x),
                  image.min.y + float((py + 0.5) / scene.height * image.size.y));
}

Rect fitImage(const Rect& area, int sceneWidth, int sceneHeight) {
    const float aspect = float(sceneWidth) / float(std::max(1, sceneHeight));
    float w = std::floor(std::min(area.size.x, area.size.y * aspect));
    float h = std::floor(w / aspect);
    if (h > area.size.y) {
        h = std::floor(area.size.y);
        w = std::floor(h * aspect);
    }
    w = std::max(w, 1.0f);
    h = std::max(h, 1.0f);
    return {{std::floor(area.min.x + (area.size.x - w) / 2), std::floor(area.min.y + (area.size.y - h) / 2)}, {w, h}};
}

Rect drawBankImage(ManagedImage& m, ImVec2 box, int sceneWidth, int sceneHeight) {
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const Rect fitted = fitImage({cursor, box}, sceneWidth, sceneHeight);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (m.texture.valid())
        dl->AddImage(m.texture.id(), fitted.min, fitted.max());
    else
        dl->AddRectFilled(fitted.min, fitted.max(), IM_COL32(30, 30, 34, 255));
    ImGui::Dummy(box);
    return fitted;
}

std::optional<Gizmo> gizmoOnScreen(const AppContext& ctx, int i) {
    const Scene& scene = ctx.state.scene;
    if (i < 0 || i >= int(scene.lights.size())) return std::nullopt;
    auto p = projectToScreen(scene.camera, gizmoAnchor(scene.camera, scene.lights[std::size_t(i)]), ctx.view);
    if (!p) return std::nullopt;
    Gizmo gz{i, *p};
    const Rect& img = ctx.view.image;
    const float inset = 12;
    const ImVec2 lo(img.min.x + inset, img.min.y + inset), hi(img.max().x - inset, img.max().y - inset);
    if (p->x < lo.x || p->y < lo.y || p->x > hi.x || p->y > hi.y) {
        gz.offscreen = true;
        gz.at = ImVec2(std::clamp(p->x, lo.x, hi.x), std::clamp(p->y, lo.y, hi.y));
        const float dx = p->x - gz.at.x, dy = p->y - gz.at.y, len = std::max(1e-3f, std::sqrt(dx * dx + dy * dy));
        gz.outward = ImVec2(dx / len, dy / len);
    }
    return gz;
}

ImU32 lightGizmoColor(const Light& light) {
    Color c{1, 1, 1};
    std::visit(
        [&](const auto& l) {
            if constexpr (requires { l.intensity; })
                c = l.intensity;
            else if constexpr (requires { l.radiance; })
                c = l.radiance;
        },
        light.source);
    const double m = std::max({c.r, c.g, c.b, 1e-9});
    auto level = [&](double v) { return int(std::clamp(60.0 + 195.0 * v / m, 0.0, 255.0)); };
    return IM_COL32(level(c.r), level(c.g), level(c.b), 255);
}

void beginBannerWindow(const char* id, ImVec2 at, float width, ImVec4 background, ImVec4 border) {
    ImGui::SetNextWindowPos(at);
    ImGui::SetNextWindowSize(ImVec2(width, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, background);
    ImGui::PushStyleColor(ImGuiCol_Border, border);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 4);
    ImGui::Begin(id, nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
}

void endBannerWindow() {
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor(2);
}

namespace {
std::vector<std::string> linesAtSpaces(const std::string& text, float width) {
    return wrapAtSpaces(text, width,
                        [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; });
}
}  // namespace

void textWrappedAtSpaces(const std::string& text, float width) {
    if (width <= 0) width = std::max(40.0f, ImGui::GetContentRegionAvail().x);
    for (const std::string& line : linesAtSpaces(text, width)) ImGui::TextUnformatted(line.c_str());
}

std::string wrappedAtSpaces(const std::string& text, float width) {
    std::string joined;
    for (const std::string& line : linesAtSpaces(text, width)) {
        if (!joined.empty()) joined += '\n';
        joined += line;
    }
    return joined;
}

void sameLineIfRoom(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

float comboWidthFor(const std::vector<std::string>& labels) {
    float widest = 0;
    for (const std::string& l : labels) widest = std::max(widest, ImGui::CalcTextSize(l.c_str()).x);
    // The preview's padding on both sides and the arrow button (a square of the frame's height).
    return widest + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetFrameHeight();
}

void helpMarker(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

RenderRequest sceneRequest(const LabState& st, const Services& services, int width, int height, Term term,
                           bool allowFalseColour) {
    RenderRequest r;
    r.scene = &st.scene;
    r.width = width;
    r.height = height;
    r.term = term;
    r.geometryKey = st.revisions.geometry;
    r.lightingKey = st.revisions.lighting;
    r.falseColour = allowFalseColour && st.falseColour && term == Term::Total;
    if (services.student.on()) r.impl = ShadingImpl::Student;  // the student's functions, core where missing
    return r;
}

RenderRequest variantRequest(const DerivedImages& images, const Scene& variant, int width, int height, Term term) {
    RenderRequest r;
    r.scene = &variant;
    r.width = width;
    r.height = height;
    r.term = term;
    r.geometryKey = images.sceneGeneration;
    r.lightingKey = images.sceneGeneration;
    r.falseColour = false;
    return r;
}

}  // namespace lightlab::lab::ui
