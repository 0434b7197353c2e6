#pragma once
/// \file arrow_layout.hpp
/// Where the 3D view draws the pinned point's arrows and their labels on the screen: each label
/// beside its arrowhead (beyond the tip, never on the shaft or the head), nearly parallel arrows
/// kept apart (the later one drawn shorter, so both heads and labels show), labels pushed off each
/// other and off the pin's ring. Plain 2D geometry, no lighting and no UI.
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

/// Lay out arrows in the given order (earlier ones keep their length).
std::vector<PlacedArrow> layoutArrows(const std::vector<ScreenArrow>&, const ArrowLayoutRules& = {});

/// Whether two rectangles overlap.
bool rectanglesOverlap(glm::vec2 aMin, glm::vec2 aMax, glm::vec2 bMin, glm::vec2 bMax);

}  // namespace lightlab::lab
