#include "app/ui/legibility_probe.hpp"

#include <cmath>
#include <map>

#include <imgui.h>
#include <imgui_internal.h>

#include "app/ui/draw_helpers.hpp"

namespace lightlab::lab::ui {

namespace {
using Json = nlohmann::ordered_json;

struct GlyphRef {
    const ImFont* font = nullptr;
    const ImFontGlyph* glyph = nullptr;
};

/// Every glyph of the atlas, by the texel of its top left corner.
class GlyphIndex {
public:
    explicit GlyphIndex(const ImFontAtlas& atlas) : w_(float(atlas.TexWidth)), h_(float(atlas.TexHeight)) {
        for (const ImFont* font : atlas.Fonts)
            for (const ImFontGlyph& g : font->Glyphs)
                if (g.Visible) byCorner_[key(g.U0, g.V0)] = {font, &g};
    }
    /// The glyph whose texture rectangle is [u0, u1] × [v0, v1], or contains it (a cut glyph).
    std::pair<GlyphRef, bool> find(float u0, float v0, float u1, float v1) const {
        if (auto it = byCorner_.find(key(u0, v0)); it != byCorner_.end()) {
            const ImFontGlyph& g = *it->second.glyph;
            return {it->second, !(near(g.U1, u1, w_) && near(g.V1, v1, h_))};
        }
        for (const auto& [k, ref] : byCorner_) {
            const ImFontGlyph& g = *ref.glyph;
            if (u0 >= g.U0 - 0.5f / w_ && u1 <= g.U1 + 0.5f / w_ && v0 >= g.V0 - 0.5f / h_ && v1 <= g.V1 + 0.5f / h_)
                return {ref, true};
        }
        return {{}, false};
    }

private:
    static bool near(float a, float b, float size) { return std::abs(a - b) * size < 0.5f; }
    std::pair<int, int> key(float u, float v) const { return {int(std::lround(u * w_)), int(std::lround(v * h_))}; }
    float w_, h_;
    std::map<std::pair<int, int>, GlyphRef> byCorner_;
};

/// The window that owns a draw list (nullptr for the foreground list).
const ImGuiWindow* ownerOf(const ImDrawList* list) {
    for (const ImGuiWindow* win : GImGui->Windows)
        if (win->DrawList == list) return win;
    return nullptr;
}

/// Tooltips and open menus lie over other text by design, for as long as the mouse asks for them.
bool transient(const ImGuiWindow* win) {
    return win && (win->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup));
}

DrawnWindow windowOf(const ImDrawList* list) {
    DrawnWindow w;
    if (const ImGuiWindow* win = ownerOf(list)) {
        w.name = win->Name;
        w.rect = {win->Pos.x, win->Pos.y, win->Pos.x + win->Size.x, win->Pos.y + win->Size.y};
        w.scrollsX = win->ScrollbarX;
        w.scrollsY = win->ScrollbarY;
        // What this frame laid out (items' far edges) against where content shows; a menu bar lays
        // its items out above the content area, so it is measured across only.
        const ImRect& inner = win->InnerClipRect;
        const bool menuBar = win->Flags & ImGuiWindowFlags_MenuBar;
        w.visible = {inner.Min.x, inner.Min.y, inner.Max.x, menuBar ? win->Pos.y + win->Size.y : inner.Max.y};
        w.laidOut = {win->Pos.x, win->Pos.y, win->DC.CursorMaxPos.x, win->DC.CursorMaxPos.y};
        const ImGuiWindowFlags f = win->Flags;
        w.overlay = !(f & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup |
                           ImGuiWindowFlags_NoBringToFrontOnFocus)) &&
                    w.name != "##MainMenuBar";
        return w;
    }
    // The foreground list: the whole display, nothing scrolls.
    const ImVec2 d = ImGui::GetIO().DisplaySize;
    w.name = list->_OwnerName ? list->_OwnerName : "##Foreground";
    w.rect = {0, 0, d.x, d.y};
    return w;
}

/// The glyph quads of one draw list: six indices (0 1 2 0 2 3 from a base vertex) whose texture
/// coordinates are a glyph's rectangle in the font atlas.
void collectGlyphs(const ImDrawList& list, int listIndex, const GlyphIndex& glyphs, ImTextureID fontTexture,
                   std::vector<GlyphQuad>& out) {
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
        if (cmd.UserCallback || cmd.TextureId != fontTexture) continue;
        const Box clip{cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w};
        const ImDrawIdx* idx = list.IdxBuffer.Data + cmd.IdxOffset;
        for (unsigned i = 0; i + 6 <= cmd.ElemCount;) {
            const unsigned b = idx[i];
            const bool quad = idx[i + 1] == b + 1 && idx[i + 2] == b + 2 && idx[i + 3] == b && idx[i + 4] == b + 2 &&
                              idx[i + 5] == b + 3;
            if (!quad) {
                i += 3;
                continue;
            }
            const ImDrawVert* v = list.VtxBuffer.Data + cmd.VtxOffset + b;
            const float u0 = std::min(v[0].uv.x, v[2].uv.x), u1 = std::max(v[0].uv.x, v[2].uv.x);
            const float v0 = std::min(v[0].uv.y, v[2].uv.y), v1 = std::max(v[0].uv.y, v[2].uv.y);
            const auto [ref, cut] = glyphs.find(u0, v0, u1, v1);
            if (!ref.glyph) {
                i += 3;
                continue;
            }
            const ImFontGlyph& g = *ref.glyph;
            GlyphQuad q;
            q.list = listIndex;
            q.clip = clip;
            q.quad = {std::min(v[0].pos.x, v[2].pos.x), std::min(v[0].pos.y, v[2].pos.y),
                      std::max(v[0].pos.x, v[2].pos.x), std::max(v[0].pos.y, v[2].pos.y)};
            // The scale the text was drawn at (a font drawn larger or smaller than its atlas size).
            const float scale = !cut && g.Y1 > g.Y0 ? q.quad.height() / (g.Y1 - g.Y0) : 1.0f;
            // A cut glyph lost its left or top part only if the quad starts at the clip edge.
            const bool cutLeft = cut && std::abs(q.quad.x0 - clip.x0) < 0.5f;
            const bool cutTop = cut && std::abs(q.quad.y0 - clip.y0) < 0.5f;
            q.penX = (cutLeft ? clip.x0 - (u0 - g.U0) / (g.U1 - g.U0) * (g.X1 - g.X0) : q.quad.x0) - g.X0 * scale;
            q.lineY = (cutTop ? clip.y0 - (v0 - g.V0) / (g.V1 - g.V0) * (g.Y1 - g.Y0) : q.quad.y0) - g.Y0 * scale;
            q.advance = g.AdvanceX * scale;
            q.fontSize = ref.font->FontSize * scale;
            q.codepoint = char32_t(g.Codepoint);
            q.cut = cut;
            out.push_back(q);
            i += 6;
        }
    }
}

std::vector<Mark> marksOf(const AppContext& ctx) {
    std::vector<Mark> marks;
    if (ctx.mainView != MainView::Scene3D || !ctx.view.valid()) return marks;
    const Scene& scene = ctx.state.scene;
    for (std::size_t i = 0; i < ctx.state.pins.size(); ++i) {
        const Pin& p = ctx.state.pins[i];
        const ImVec2 at = screenOfScenePixel(scene, ctx.view.image, p.px, p.py);
        marks.push_back({"pin " + std::to_string(i + 1), at.x, at.y});
    }
    for (int i = 0; i < int(scene.lights.size()); ++i)
        if (const auto g = gizmoOnScreen(ctx, i))
            marks.push_back({"light " + scene.lights[std::size_t(i)].name, g->at.x, g->at.y});
    return marks;
}

Json boxJson(const Box& b) { return Json::array({b.x0, b.y0, b.width(), b.height()}); }

Json itemJson(const LegibilityReport& r, int i) {
    const TextItem& t = r.items[std::size_t(i)];
    return {{"window", t.list >= 0 && t.list < int(r.windows.size()) ? r.windows[std::size_t(t.list)].name : ""},
            {"text", t.text},
            {"rect", boxJson(t.box)},
            {"clip", boxJson(t.clip)}};
}
}  // namespace

LegibilityReport measureLegibility(const AppContext& ctx) {
    const ImDrawData* data = ImGui::GetDrawData();
    std::vector<DrawnWindow> windows;
    std::vector<GlyphQuad> quads;
    if (data && data->Valid) {
        const ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
        const GlyphIndex glyphs(atlas);
        for (int l = 0; l < data->CmdListsCount; ++l) {
            const ImDrawList* list = data->CmdLists[l];
            windows.push_back(windowOf(list));
            if (!transient(ownerOf(list))) collectGlyphs(*list, l, glyphs, atlas.TexID, quads);
        }
    }
    return findLegibilityFaults(groupGlyphs(quads), std::move(windows), marksOf(ctx));
}

nlohmann::ordered_json legibilityJson(const LegibilityReport& r) {
    Json clipped = Json::array(), overlapping = Json::array(), covered = Json::array();
    for (const auto& c : r.clipped) clipped.push_back(itemJson(r, c.item));
    for (const auto& o : r.overlapping) overlapping.push_back(Json::array({itemJson(r, o.a), itemJson(r, o.b)}));
    for (const auto& c : r.covered) {
        const Mark& m = r.marks[std::size_t(c.mark)];
        Json j = {{"mark", m.name}, {"at", Json::array({m.x, m.y})}};
        if (c.item >= 0) j["text"] = itemJson(r, c.item);
        if (c.window >= 0)
            j["window"] = {{"name", r.windows[std::size_t(c.window)].name},
                           {"rect", boxJson(r.windows[std::size_t(c.window)].rect)}};
        covered.push_back(j);
    }
    Json cutOff = Json::array();
    for (const auto& c : r.cutOff) {
        const DrawnWindow& w = r.windows[std::size_t(c.window)];
        cutOff.push_back({{"window", w.name}, {"visible", boxJson(w.visible)}, {"laid_out", boxJson(w.laidOut)}});
    }
    Json texts = Json::array();
    for (int i = 0; i < int(r.items.size()); ++i) texts.push_back(itemJson(r, i));
    return {
        {"text_items", r.items.size()}, {"marks", r.marks.size()},  {"clipped", clipped}, {"cut_off_windows", cutOff},
        {"overlapping", overlapping},   {"covered_marks", covered}, {"texts", texts}};
}

}  // namespace lightlab::lab::ui
