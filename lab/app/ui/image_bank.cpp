#include "app/ui/image_bank.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace lightlab::lab {

ManagedImage& ImageBank::request(const std::string& name, const RenderRequest& request, int priority) {
    ManagedImage& m = images_[name];
    m.request = request;
    m.priority = priority;
    m.requested = true;
    return m;
}

ManagedImage* ImageBank::find(const std::string& name) {
    auto it = images_.find(name);
    return it == images_.end() ? nullptr : &it->second;
}

const ManagedImage* ImageBank::find(const std::string& name) const {
    auto it = images_.find(name);
    return it == images_.end() ? nullptr : &it->second;
}

void ImageBank::process(bool interacting, double budgetMs, bool complete) {
    std::vector<ManagedImage*> order;
    for (auto& [name, m] : images_)
        if (m.requested) order.push_back(&m);
    std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->priority < b->priority; });
    const auto start = std::chrono::steady_clock::now();
    for (ManagedImage* m : order) {
        const double spent =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        bool changed = false;
        if (complete) {
            const bool before = m->image.matches(m->request) && m->image.refined();
            m->image.complete(m->request);
            changed = !before || !m->texture.valid();
        } else {
            // The first image (the 3D view) always gets its share; the others only what is left of the
            // budget -- while the user drags they may stay behind, and catch up once things are still.
            const double left = budgetMs - spent;
            if (m != order.front() && left < 2.0 && (interacting || m->image.matches(m->request))) continue;
            changed = m->image.update(m->request, interacting, std::max(left, 2.0));
        }
        if (changed || (!m->texture.valid() && m->image.width() > 0))
            m->texture.upload(m->image.width(), m->image.height(), m->image.rgba());
    }
}

void ImageBank::endFrame() {
    for (auto& [name, m] : images_) m.requested = false;
}

bool ImageBank::allRefined() const {
    for (const auto& [name, m] : images_)
        if (m.requested && !(m.image.matches(m.request) && m.image.refined())) return false;
    return true;
}

}  // namespace lightlab::lab
