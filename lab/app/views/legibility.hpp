#pragma once
/// \file legibility.hpp
/// Is every text the lab drew readable? From the glyph quads of a drawn frame (lab/app/ui/legibility_probe.cpp
/// reads them out of ImGui's draw lists) this file rebuilds the text items and finds the three faults
/// of docs/lab.md#layout-and-legibility: text cut at its window's edge, text over other text, and text or an
/// overlay window over a pinned pixel or a light's handle. Plain geometry, so it is tested without a window.
#include <string>
#include <vector>

namespace lightlab::lab {

/// An axis-aligned rectangle in window pixels, [x0, x1) × [y0, y1).
struct Box {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    /// The common part of two boxes (empty when it has no area).
    Box intersection(const Box&) const;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// One glyph as drawn: its quad, the pen position (top of the line) and the advance it was laid out
/// with, and the clip rectangle of the draw command.
struct GlyphQuad {
    int list = 0;  ///< index into the windows of the frame (the draw list that drew it)
    Box clip;
    Box quad;
    float penX = 0, lineY = 0, advance = 0, fontSize = 0;
    char32_t codepoint = 0;
    bool cut = false;  ///< only a part of the glyph was drawn (clipped on the CPU)
};

/// A line of text: the glyphs drawn one after the other on one line, by one draw list, in one font.
struct TextItem {
    int list = 0;
    std::string text;  ///< UTF-8
    Box box;           ///< the union of its glyph quads
    Box clip;
    float lineY = 0, fontSize = 0;
    bool cut = false;
    /// The band between the line's ascender and descender zones: two items whose cores meet are
    /// text over text; touching descenders and umlauts of adjacent lines are not.
    Box core() const;
};

/// Group glyph quads (in drawing order) into text items. A space (which draws nothing) keeps the
/// item going; a jump back, to another line, font or clip rectangle, or a gap wider than an em starts
/// a new one.
std::vector<TextItem> groupGlyphs(const std::vector<GlyphQuad>&);

/// What is known about the window behind each draw list.
struct DrawnWindow {
    std::string name;
    Box rect;
    bool scrollsX = false, scrollsY = false;  ///< content beyond that edge is reached by a scrollbar
    bool overlay = false;                     ///< a floating window over the views (banner, formula)
    /// Where the window shows its content, and how far what it laid out reaches. ImGui does not draw
    /// an item wholly outside the window, so only this tells of text cut off entirely.
    Box visible{}, laidOut{};  // {}: a window given by name, rect and flags alone has them empty
};

/// A point that must stay visible: a pinned pixel or a light's handle, in window pixels.
struct Mark {
    std::string name;  ///< "pin 1", "light key", ...
    float x = 0, y = 0;
};

struct LegibilityReport {
    struct Clipped {
        int item = 0;
    };
    struct Overlap {
        int a = 0, b = 0;
    };
    struct CutOff {
        int window = 0;
    };
    struct Covered {
        int mark = 0;
        int item = -1;    ///< the text item over the mark, or -1
        int window = -1;  ///< the overlay window over the mark, or -1
    };
    std::vector<TextItem> items;
    std::vector<DrawnWindow> windows;
    std::vector<Mark> marks;
    std::vector<Clipped> clipped;
    std::vector<Overlap> overlapping;
    std::vector<Covered> covered;
    std::vector<CutOff> cutOff;
    bool clean() const { return clipped.empty() && overlapping.empty() && covered.empty() && cutOff.empty(); }
};

/// How far around a mark nothing may be drawn (pixels): a pin's cross and a handle's disc.
inline constexpr float kMarkRadius = 4;

/// Find the faults. An item is clipped when a glyph was cut or reaches past its clip rectangle by
/// more than half a pixel (along an axis its window has no scrollbar for); a window cuts off content
/// when what it laid out reaches past where it shows content in the same way; two items overlap when
/// their cores meet; a mark is covered when a text item's box or an overlay window comes within
/// kMarkRadius of it.
LegibilityReport findLegibilityFaults(std::vector<TextItem> items, std::vector<DrawnWindow> windows,
                                      std::vector<Mark> marks);

}  // namespace lightlab::lab
