#include "app/views/legibility.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab::lab {

namespace {
void appendUtf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out += char(c);
    } else if (c < 0x800) {
        out += char(0xC0 | (c >> 6));
        out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += char(0xE0 | (c >> 12));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    } else {
        out += char(0xF0 | (c >> 18));
        out += char(0x80 | ((c >> 12) & 0x3F));
        out += char(0x80 | ((c >> 6) & 0x3F));
        out += char(0x80 | (c & 0x3F));
    }
}

Box unite(const Box& a, const Box& b) {
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

bool sameBox(const Box& a, const Box& b) {
    return std::abs(a.x0 - b.x0) < 0.01f && std::abs(a.y0 - b.y0) < 0.01f && std::abs(a.x1 - b.x1) < 0.01f &&
           std::abs(a.y1 - b.y1) < 0.01f;
}

/// Does glyph g continue item t on the same line?
bool continues(const TextItem& t, const GlyphQuad& last, const GlyphQuad& g) {
    if (g.list != t.list || !sameBox(g.clip, t.clip)) return false;
    if (std::abs(g.fontSize - t.fontSize) > 0.5f || std::abs(g.lineY - t.lineY) > 0.5f) return false;
    const float gap = g.penX - (last.penX + last.advance);
    return gap > -1.0f && gap <= t.fontSize;
}

/// Whether an item reaches past its clip rectangle along an axis its window does not scroll.
bool reachesPastClip(const TextItem& t, const DrawnWindow* w) {
    // A glyph's quad may reach a pixel past its pen (its antialiased fringe) without any of its ink cut.
    constexpr float slack = 1.0f;
    const bool scrollsX = w && w->scrollsX, scrollsY = w && w->scrollsY;
    if (!scrollsX && (t.box.x0 < t.clip.x0 - slack || t.box.x1 > t.clip.x1 + slack)) return true;
    if (!scrollsY && (t.box.y0 < t.clip.y0 - slack || t.box.y1 > t.clip.y1 + slack)) return true;
    return false;
}

bool cutsOff(const DrawnWindow& w) {
    // A view filling its window to the last pixel reaches past the clip rectangle, which keeps off
    // the window's 1 px border: that is no cut-off content.
    constexpr float slack = 1.5f;
    if (w.laidOut.empty() || w.visible.empty()) return false;
    return (!w.scrollsX && w.laidOut.x1 > w.visible.x1 + slack) || (!w.scrollsY && w.laidOut.y1 > w.visible.y1 + slack);
}

bool nearMark(const Box& b, const Mark& m) {
    return Box{b.x0 - kMarkRadius, b.y0 - kMarkRadius, b.x1 + kMarkRadius, b.y1 + kMarkRadius}.contains(m.x, m.y);
}
}  // namespace

Box Box::intersection(const Box& o) const {
    Box r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
    if (r.empty()) return {};
    return r;
}

Box TextItem::core() const { return {box.x0, lineY + 0.25f * fontSize, box.x1, lineY + 0.75f * fontSize}; }

std::vector<TextItem> groupGlyphs(const std::vector<GlyphQuad>& glyphs) {
    std::vector<TextItem> items;
    const GlyphQuad* last = nullptr;
    for (const GlyphQuad& g : glyphs) {
        if (!last || items.empty() || !continues(items.back(), *last, g)) {
            TextItem t;
            t.list = g.list;
            t.box = g.quad;
            t.clip = g.clip;
            t.lineY = g.lineY;
            t.fontSize = g.fontSize;
            items.push_back(t);
        } else {
            TextItem& t = items.back();
            // A gap of a space or more drew nothing (spaces are not drawn): put the space back.
            if (g.penX - (last->penX + last->advance) > 0.15f * t.fontSize) t.text += ' ';
            t.box = unite(t.box, g.quad);
        }
        TextItem& t = items.back();
        appendUtf8(t.text, g.codepoint);
        t.cut = t.cut || g.cut;
        last = &g;
    }
    return items;
}

LegibilityReport findLegibilityFaults(std::vector<TextItem> items, std::vector<DrawnWindow> windows,
                                      std::vector<Mark> marks) {
    LegibilityReport r;
    r.items = std::move(items);
    r.windows = std::move(windows);
    r.marks = std::move(marks);
    auto windowOf = [&](const TextItem& t) -> const DrawnWindow* {
        return t.list >= 0 && t.list < int(r.windows.size()) ? &r.windows[std::size_t(t.list)] : nullptr;
    };
    // What is drawn of each item: its core within its clip rectangle (a line scrolled out of its
    // child window is not seen, so it lies over nothing).
    std::vector<Box> shown;
    shown.reserve(r.items.size());
    for (const TextItem& t : r.items) shown.push_back(t.core().intersection(t.clip));
    for (int i = 0; i < int(r.items.size()); ++i) {
        const TextItem& t = r.items[std::size_t(i)];
        if (t.cut || reachesPastClip(t, windowOf(t))) r.clipped.push_back({i});
        for (int j = i + 1; j < int(r.items.size()); ++j)
            if (!shown[std::size_t(i)].intersection(shown[std::size_t(j)]).empty()) r.overlapping.push_back({i, j});
    }
    for (int w = 0; w < int(r.windows.size()); ++w)
        if (cutsOff(r.windows[std::size_t(w)])) r.cutOff.push_back({w});
    for (int m = 0; m < int(r.marks.size()); ++m) {
        const Mark& mark = r.marks[std::size_t(m)];
        for (int i = 0; i < int(r.items.size()); ++i)
            if (nearMark(r.items[std::size_t(i)].box, mark)) r.covered.push_back({m, i, -1});
        for (int w = 0; w < int(r.windows.size()); ++w)
            if (r.windows[std::size_t(w)].overlay && nearMark(r.windows[std::size_t(w)].rect, mark))
                r.covered.push_back({m, -1, w});
    }
    return r;
}

}  // namespace lightlab::lab
