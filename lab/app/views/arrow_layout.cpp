#include "app/views/arrow_layout.hpp"

#include <cmath>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace lightlab::lab {

namespace {
/// The label's rectangle with its near side `gap` beyond `tip` in the direction `dir` (unit).
void besideTip(glm::vec2 tip, glm::vec2 dir, glm::vec2 size, float gap, glm::vec2& min, glm::vec2& max) {
    // The rectangle's centre moves out along dir until its edge, not its centre, is `gap` away.
    const float reach = 0.5f * (std::abs(dir.x) * size.x + std::abs(dir.y) * size.y) + gap;
    const glm::vec2 centre = tip + dir * reach;
    min = centre - 0.5f * size;
    max = centre + 0.5f * size;
}

bool overlapsAny(const std::vector<PlacedArrow>& placed, glm::vec2 min, glm::vec2 max) {
    for (const auto& p : placed)
        if (rectanglesOverlap(min, max, p.labelMin, p.labelMax)) return true;
    return false;
}

/// Whether the rectangle comes within `radius` of `c`.
bool touchesCircle(glm::vec2 min, glm::vec2 max, glm::vec2 c, float radius) {
    const glm::vec2 nearest = glm::clamp(c, min, max);
    return glm::length(nearest - c) < radius;
}
}  // namespace

bool rectanglesOverlap(glm::vec2 aMin, glm::vec2 aMax, glm::vec2 bMin, glm::vec2 bMax) {
    return aMin.x < bMax.x && bMin.x < aMax.x && aMin.y < bMax.y && bMin.y < aMax.y;
}

int firstFreeBox(const std::vector<ScreenBox>& candidates, const std::vector<ScreenBox>& obstacles,
                 const ScreenBox& bounds) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const ScreenBox& c = candidates[i];
        if (c.min.x < bounds.min.x || c.min.y < bounds.min.y || c.max.x > bounds.max.x || c.max.y > bounds.max.y)
            continue;
        bool free = true;
        for (const ScreenBox& o : obstacles) free = free && !rectanglesOverlap(c.min, c.max, o.min, o.max);
        if (free) return int(i);
    }
    return -1;
}

std::vector<ScreenBox> cornerBoxes(const ScreenBox& within, glm::vec2 size, float margin, glm::vec2 pad,
                                   std::initializer_list<Corner> order) {
    std::vector<ScreenBox> boxes;
    for (const Corner c : order) {
        const bool left = c == Corner::TopLeft || c == Corner::BottomLeft;
        const bool top = c == Corner::TopLeft || c == Corner::TopRight;
        const glm::vec2 at(left ? within.min.x + margin : within.max.x - size.x - margin,
                           top ? within.min.y + margin : within.max.y - size.y - margin);
        boxes.push_back({at - pad, at + (size + pad)});
    }
    return boxes;
}

std::vector<PlacedArrow> layoutArrows(const std::vector<ScreenArrow>& arrows, const ArrowLayoutRules& rules,
                                      const ArrowSurroundings& around) {
    const float cosParallel = std::cos(rules.parallelDeg * std::numbers::pi_v<float> / 180.0f);
    // First every arrow's drawn tip (an arrow nearly parallel to an earlier one is shortened), so that
    // a label can keep clear of the heads of arrows placed after it too.
    std::vector<PlacedArrow> placed(arrows.size());
    for (std::size_t i = 0; i < arrows.size(); ++i) {
        const ScreenArrow& a = arrows[i];
        glm::vec2 v = a.to - a.from;
        const float len = glm::length(v);
        for (std::size_t k = 0; k < i && len > rules.ringRadius; ++k) {
            const glm::vec2 w = arrows[k].to - arrows[k].from;
            const float wl = glm::length(w);
            if (wl > 1e-3f && glm::dot(v, w) / (len * wl) > cosParallel) v *= rules.shorten;
        }
        placed[i].tip = a.from + v;
    }
    auto coversAHead = [&](std::size_t self, glm::vec2 min, glm::vec2 max) {
        for (std::size_t k = 0; k < placed.size(); ++k)
            if (k != self && touchesCircle(min, max, placed[k].tip, 3)) return true;
        return false;
    };
    auto hitsSurroundings = [&](glm::vec2 min, glm::vec2 max) {
        for (const ScreenBox& o : around.obstacles)
            if (rectanglesOverlap(min, max, o.min, o.max)) return true;
        return false;
    };
    // A label reaching out of the bounds is moved back inside them (it would be cut at the edge).
    auto keepInside = [&](glm::vec2& min, glm::vec2& max) {
        if (!around.bounded) return;
        glm::vec2 shift(0, 0);
        for (int axis = 0; axis < 2; ++axis) {
            if (max[axis] - min[axis] > around.bounds.max[axis] - around.bounds.min[axis]) continue;
            if (min[axis] < around.bounds.min[axis]) shift[axis] = around.bounds.min[axis] - min[axis];
            if (max[axis] > around.bounds.max[axis]) shift[axis] = around.bounds.max[axis] - max[axis];
        }
        min += shift;
        max += shift;
    };
    for (std::size_t i = 0; i < arrows.size(); ++i) {
        const ScreenArrow& a = arrows[i];
        PlacedArrow& p = placed[i];
        const float len = glm::length(a.to - a.from);
        // An arrow seen nearly end-on (e toward a local viewer) has no direction on the screen: its
        // label goes up and to the right, outside the pin's ring.
        const glm::vec2 dir = len > 1e-3f ? (a.to - a.from) / len : glm::normalize(glm::vec2(1, -1));
        const glm::vec2 anchor = len > rules.ringRadius ? p.tip : a.from + dir * rules.ringRadius;
        besideTip(anchor, dir, a.labelSize, rules.gap, p.labelMin, p.labelMax);
        // Push the label along the arrow's perpendicular, alternately to either side, until it is
        // clear of the labels placed so far, of every other arrowhead and of the pin's ring.
        const std::vector<PlacedArrow> before(placed.begin(), placed.begin() + std::ptrdiff_t(i));
        const glm::vec2 side(-dir.y, dir.x);
        const glm::vec2 min0 = p.labelMin, max0 = p.labelMax;
        keepInside(p.labelMin, p.labelMax);
        auto blocked = [&] {
            return overlapsAny(before, p.labelMin, p.labelMax) || coversAHead(i, p.labelMin, p.labelMax) ||
                   touchesCircle(p.labelMin, p.labelMax, a.from, rules.ringRadius) ||
                   hitsSurroundings(p.labelMin, p.labelMax);
        };
        // First along the arrow's perpendicular, then (where that side is crowded) also further out
        // along the arrow: 16 positions on each of 3 rings.
        const float step0 = 0.6f * a.labelSize.y;
        for (int ring = 0, step = 1; ring < 3 && blocked(); step = step == 16 ? (++ring, 1) : step + 1) {
            const float shift = float((step + 1) / 2) * step0 * (step % 2 ? 1.0f : -1.0f);
            const glm::vec2 out = dir * (float(ring) * (a.labelSize.y + rules.gap));
            p.labelMin = min0 + side * shift + out;
            p.labelMax = max0 + side * shift + out;
            keepInside(p.labelMin, p.labelMax);
        }
    }
    return placed;
}

}  // namespace lightlab::lab
