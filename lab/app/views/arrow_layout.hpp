#pragma once
/// \file arrow_layout.hpp
/// Where the 3D view draws the pinned point's arrows and their labels on the screen: each label
/// beside its arrowhead (beyond the tip, never on the shaft or the head), nearly parallel arrows
/// kept apart (the later one drawn shorter, so both heads and labels show), labels pushed off each
/// other and off the pin's ring. Plain 2D geometry, no lighting and no UI.
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace lightlab::lab {

struct ScreenArrow {
    glm::vec2 from{0, 0}, to{0, 0};  ///< the arrow as projected (screen pixels)
    glm::vec2 labelSize{0, 0};       ///< the label's text size
};

struct PlacedArrow {
    glm::vec2 tip{0, 0};                       ///< where the arrowhead is drawn (may be shorter than `to`)
    glm::vec2 labelMin{0, 0}, labelMax{0, 0};  ///< the label's rectangle
};

struct ArrowLayoutRules {
    float parallelDeg = 12;  ///< arrows closer than this on the screen count as nearly parallel
    float shorten = 0.72f;   ///< the later of two nearly parallel arrows is drawn this much shorter
    float gap = 5;           ///< pixels between a tip and its label
    float ringRadius = 12;   ///< the pin's ring around `from`: labels stay outside it
};

/// A rectangle on the screen (pixels), min inclusive, max exclusive.
struct ScreenBox {
    glm::vec2 min{0, 0}, max{0, 0};
};

/// What else is on the screen: rectangles a label must keep clear of (other text, the inset, marks
/// such as the light handles) and the rectangle every label must stay inside (the image).
struct ArrowSurroundings {
    std::vector<ScreenBox> obstacles;
    bool bounded = false;
    ScreenBox bounds;
};

/// Lay out arrows in the given order (earlier ones keep their length).
std::vector<PlacedArrow> layoutArrows(const std::vector<ScreenArrow>&, const ArrowLayoutRules& = {},
                                      const ArrowSurroundings& = {});

/// The first of the candidate rectangles (in order of preference) that lies inside `bounds` and meets
/// none of the obstacles, or -1: where an overlay can go without covering anything.
int firstFreeBox(const std::vector<ScreenBox>& candidates, const std::vector<ScreenBox>& obstacles,
                 const ScreenBox& bounds);

enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };

/// Where an overlay of `size` may go, one candidate per corner of `within` in the order given: its
/// text `margin` in from the edges, the box grown by `pad` on every side (the plate around a label).
std::vector<ScreenBox> cornerBoxes(const ScreenBox& within, glm::vec2 size, float margin, glm::vec2 pad,
                                   std::initializer_list<Corner> order);

/// Whether two rectangles overlap.
bool rectanglesOverlap(glm::vec2 aMin, glm::vec2 aMax, glm::vec2 bMin, glm::vec2 bMax);

}  // namespace lightlab::lab
