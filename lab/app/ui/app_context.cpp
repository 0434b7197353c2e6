#include "app/ui/app_context.hpp"

#include <algorithm>
#include <numeric>

namespace lightlab::lab {

Layout computeLayout(ImVec2 display, float menuHeight, bool presentation) {
    Layout l;
    l.menuHeight = presentation ? 0 : menuHeight;
    const float top = l.menuHeight;
    const float h = std::max(100.0f, display.y - top);
    if (presentation) {
        l.mainArea = {{0, 0}, {display.x, display.y}};
        return l;
    }
    const float leftWidth = std::floor(display.x * 0.58f);
    const float mainHeight = std::floor(h * 0.66f);
    l.mainArea = {{0, top}, {leftWidth, mainHeight}};
    l.bottomLeft = {{0, top + mainHeight}, {leftWidth, h - mainHeight}};
    const float rightWidth = display.x - leftWidth;
    // The cross-section below the inspector gets 38 % of the height, and at least 360 px where that
    // leaves the inspector half: its plot (the lecture's figure) needs about 180 px beside its
    // controls and legend, which 38 % of a 1024×768 projector's window does not leave.
    const float crossHeight = std::max(std::floor(h * 0.38f), std::min(std::floor(h * 0.5f), 360.0f));
    const float inspectorHeight = h - crossHeight;
    l.inspector = {{leftWidth, top}, {rightWidth, inspectorHeight}};
    l.crossSection = {{leftWidth, top + inspectorHeight}, {rightWidth, h - inspectorHeight}};
    return l;
}

void FrameStats::add(double ms) {
    recentMs.push_back(ms);
    if (recentMs.size() > 120) recentMs.pop_front();
    sessionMs.push_back(ms);
}

double FrameStats::averageMs() const {
    if (recentMs.empty()) return 0;
    return std::accumulate(recentMs.begin(), recentMs.end(), 0.0) / double(recentMs.size());
}

double FrameStats::medianMs() const {
    if (recentMs.empty()) return 0;
    std::vector<double> v(recentMs.begin(), recentMs.end());
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

bool inspectingHover(const LabState& state, const ViewState& view) {
    return view.followMouse && state.hover.has_value();
}

const Pin* inspectedPin(const LabState& state, const ViewState& view) {
    if (inspectingHover(state, view)) return &*state.hover;
    return state.selected();
}

std::string inspectedCaption(const LabState& state, const ViewState& view, const Translator& tr) {
    const Pin* pin = inspectedPin(state, view);
    if (!pin) return "";
    const std::string which = inspectingHover(state, view)
                                  ? std::string(tr("inspector.hovered"))
                                  : format(tr("inspector.pinned"), {std::to_string(state.selectedPin + 1)});
    return format(tr("inspector.caption"), {which, std::to_string(pin->px), std::to_string(pin->py)});
}

}  // namespace lightlab::lab
