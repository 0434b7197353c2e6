// The legibility measure (app/views/legibility.hpp): text items rebuilt from glyph quads, and the
// faults found in them -- on hand-placed glyphs whose answers follow from the rules by inspection.
#include <catch2/catch.hpp>

#include "app/views/legibility.hpp"

using namespace lightlab::lab;

namespace {
const Box kWindow{0, 0, 200, 100};

/// A 16 px glyph 8 px wide at pen x on the line whose top is y.
GlyphQuad glyph(char32_t c, float x, float y, int list = 0, Box clip = kWindow) {
    GlyphQuad g;
    g.list = list;
    g.clip = clip;
    g.quad = {x + 1, y + 3, x + 8, y + 15};
    g.penX = x;
    g.lineY = y;
    g.advance = 9;
    g.fontSize = 16;
    g.codepoint = c;
    return g;
}

TextItem item(const std::string& text, Box box, float lineY, int list = 0, Box clip = kWindow) {
    TextItem t;
    t.list = list;
    t.text = text;
    t.box = box;
    t.clip = clip;
    t.lineY = lineY;
    t.fontSize = 16;
    return t;
}

std::vector<DrawnWindow> oneWindow() { return {{"panel", kWindow, false, false, false}}; }
}  // namespace

TEST_CASE("legibility: glyphs one advance apart form one item, a space gap keeps it, a jump back starts another",
          "[lab][legibility]") {
    // "ab c" on one line (the space draws nothing: c sits one advance further), then "d" back at the
    // start of the line (another item drawn over it), then "e" on the next line.
    const auto items =
        groupGlyphs({glyph('a', 10, 0), glyph('b', 19, 0), glyph('c', 37, 0), glyph('d', 10, 0), glyph('e', 10, 16)});
    REQUIRE(items.size() == 3);
    CHECK(items[0].text == "ab c");
    CHECK(items[0].box.x0 == 11);
    CHECK(items[0].box.x1 == 45);
    CHECK(items[1].text == "d");
    CHECK(items[2].text == "e");
    CHECK(items[2].lineY == 16);
}

TEST_CASE("legibility: another draw list, another clip rectangle or a gap wider than an em ends an item",
          "[lab][legibility]") {
    const Box otherClip{0, 0, 100, 100};
    const auto items = groupGlyphs(
        {glyph('a', 0, 0), glyph('b', 9, 0, 1), glyph('c', 18, 0, 1, otherClip), glyph('d', 27 + 17, 0, 1, otherClip)});
    REQUIRE(items.size() == 4);
    // Non-ASCII glyphs come back as UTF-8.
    CHECK(groupGlyphs({glyph(U'φ', 0, 0), glyph(U'≤', 9, 0)})[0].text == "φ≤");
}

TEST_CASE("legibility: text reaching past its window's clip rectangle is clipped unless the window scrolls that way",
          "[lab][legibility]") {
    const TextItem past = item("cut", {180, 10, 203, 22}, 7);        // 3 px past the right edge
    const TextItem inside = item("fits", {170, 10, 200.3f, 22}, 7);  // within half a pixel
    TextItem cut = item("fine", {10, 40, 30, 52}, 37);
    cut.cut = true;  // a glyph drawn only in part
    const TextItem below = item("below", {10, 92, 40, 104}, 89);
    auto r = findLegibilityFaults({past, inside, cut, below}, oneWindow(), {});
    REQUIRE(r.clipped.size() == 3);
    CHECK(r.clipped[0].item == 0);
    CHECK(r.clipped[1].item == 2);
    CHECK(r.clipped[2].item == 3);
    // A window scrolled vertically reaches text below its edge by scrolling: not clipped there.
    r = findLegibilityFaults({below}, {{"list", kWindow, false, true, false}}, {});
    CHECK(r.clipped.empty());
    r = findLegibilityFaults({past}, {{"list", kWindow, false, true, false}}, {});
    CHECK(r.clipped.size() == 1);
}

TEST_CASE("legibility: text over text overlaps, adjacent lines whose descenders touch do not", "[lab][legibility]") {
    // Lines 16 px apart in a 16 px font: boxes from y+3 to y+17 touch by a pixel, cores (y+4..y+12) do not.
    const TextItem line1 = item("first line", {10, 3, 90, 17}, 0);
    const TextItem line2 = item("second line", {10, 19, 100, 33}, 16);
    const TextItem over = item("over it", {60, 6, 120, 20}, 3);  // 3 px lower than line 1, from x 60
    const auto r = findLegibilityFaults({line1, line2, over}, oneWindow(), {});
    REQUIRE(r.overlapping.size() == 1);
    CHECK(r.overlapping[0].a == 0);
    CHECK(r.overlapping[0].b == 2);
    // Side by side on one line, 1 px apart: no overlap.
    CHECK(
        findLegibilityFaults({item("a", {0, 3, 10, 17}, 0), item("b", {11, 3, 20, 17}, 0)}, oneWindow(), {})
            .overlapping
            .empty());  // A line scrolled out of its child window (below its clip rectangle) is not seen: it covers nothing;
    // the same line half inside its clip rectangle still does.
    const Box child{0, 0, 200, 12};
    CHECK(findLegibilityFaults(
              {item("title", {10, 13, 90, 27}, 10), item("scrolled away", {10, 13, 90, 27}, 10, 0, child)}, oneWindow(),
              {})
              .overlapping.empty());
    CHECK(findLegibilityFaults(
              {item("title", {10, 3, 90, 17}, 0), item("half shown", {10, 3, 90, 17}, 0, 0, {0, 0, 200, 9})},
              oneWindow(), {})
              .overlapping.size() == 1);
}

TEST_CASE("legibility: text or an overlay window within the mark radius of a pin covers it, a fixed panel does not",
          "[lab][legibility]") {
    const std::vector<Mark> marks = {{"pin 1", 50, 50}, {"light key", 150, 80}};
    // The label ends 3 px left of the pin (inside kMarkRadius = 4); the other one 5 px right of the light.
    const TextItem nearPin = item("n·l", {20, 44, 47, 56}, 41);
    const TextItem clearOfLight = item("key", {155, 74, 180, 86}, 71);
    const std::vector<DrawnWindow> windows = {{"panel", kWindow, false, false, false},
                                              {"##formula", {100, 60, 200, 100}, false, false, true},
                                              {"##inspector", {0, 0, 200, 100}, false, false, false}};
    const auto r = findLegibilityFaults({nearPin, clearOfLight}, windows, marks);
    REQUIRE(r.covered.size() == 2);
    CHECK(r.covered[0].mark == 0);
    CHECK(r.covered[0].item == 0);
    CHECK(r.covered[1].mark == 1);
    CHECK(r.covered[1].window == 1);  // the overlay, not the fixed panel under both marks
    CHECK_FALSE(r.clean());
    CHECK(findLegibilityFaults({clearOfLight}, {windows[0]}, marks).clean());
}

TEST_CASE("legibility: a window that laid out more than it shows cuts it off, unless it has a scrollbar that way",
          "[lab][legibility]") {
    DrawnWindow w{"inspector", kWindow, false, false, false, {4, 3, 196, 97}, {0, 0, 230, 90}};
    auto r = findLegibilityFaults({}, {w}, {});
    REQUIRE(r.cutOff.size() == 1);  // laid out to x = 230, shows up to 196
    CHECK(r.cutOff[0].window == 0);
    w.scrollsX = true;
    CHECK(findLegibilityFaults({}, {w}, {}).cutOff.empty());
    w = {"steps", kWindow, false, false, false, {4, 3, 196, 97}, {0, 0, 190, 140}};
    CHECK(findLegibilityFaults({}, {w}, {}).cutOff.size() == 1);  // 43 px below the bottom
    w.scrollsY = true;
    CHECK(findLegibilityFaults({}, {w}, {}).clean());
}
