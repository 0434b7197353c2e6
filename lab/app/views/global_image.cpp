#include "app/views/global_image.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "lightlab/render.hpp"

namespace lightlab::lab {

namespace {
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The reductions a preview may use; the first whose estimated pass fits the frame's budget is taken.
constexpr int kPreviewScales[] = {2, 3, 4, 6, 8, 12, 16};
}  // namespace

GlobalImage::GlobalImage() = default;
GlobalImage::~GlobalImage() = default;
GlobalImage::GlobalImage(GlobalImage&&) noexcept = default;
GlobalImage& GlobalImage::operator=(GlobalImage&&) noexcept = default;

const std::vector<Color>& GlobalImage::linear() const {
    static const std::vector<Color> none;
    return render_ ? render_->mean() : none;
}

int GlobalImage::passes() const { return render_ ? render_->passes() : 0; }

double GlobalImage::meanStandardError() const { return meanStandardError_; }

void GlobalImage::restart(const GlobalRequest& req, int scale) {
    scene_ = std::make_unique<Scene>(*req.scene);
    scene_->global = req.settings;
    scene_->width = std::max(1, req.width / scale);
    scene_->height = std::max(1, req.height / scale);
    render_ = std::make_unique<global::ProgressiveRender>(*scene_, req.settings);
    key_ = req.key;
    fullWidth_ = req.width;
    fullHeight_ = req.height;
    width_ = scene_->width;
    height_ = scene_->height;
    scale_ = scale;
    finished_ = false;
    meanStandardError_ = 0;
}

void GlobalImage::addPasses(int n) {
    const auto start = Clock::now();
    render_->addPasses(n);
    const double perPass = millisecondsSince(start) / double(n);
    // The cost of a pass grows with the pixels: a preview's tells what a full pass would take.
    fullPassMs_ = perPass * double(scale_ * scale_);
}

void GlobalImage::convert() {
    // Core's display step (E18 / E19) and 8-bit levels (E20): the pixels of `lightlab render`.
    rgba_ = toRgba8(*scene_, render_->hits(), render_->mean(), Term::Total);
    meanStandardError_ = 0;
    if (render_->passes() >= 2) {
        const std::vector<Color> se = render_->standardError();
        double sum = 0;
        for (const Color& c : se) sum += double(c.r) + double(c.g) + double(c.b);
        if (!se.empty()) meanStandardError_ = sum / (3.0 * double(se.size()));
    }
    ++version_;
}

bool GlobalImage::update(const GlobalRequest& req, bool interacting, double budgetMs, bool complete) {
    if (!req.scene || req.width <= 0 || req.height <= 0) return false;
    const int target = std::max(1, req.targetPasses);
    const bool sameRequest = matches(req);
    if (complete) {
        if (!sameRequest || scale_ != 1) restart(req, 1);
        if (render_->passes() < target) {
            addPasses(target - render_->passes());
            convert();
            finished_ = true;
            return true;
        }
        finished_ = true;
        return !sameRequest;
    }
    if (interacting && !sameRequest) {
        // The light (or the camera) moves: one pass at a resolution whose pass fits the budget.
        int scale = kPreviewScales[std::size(kPreviewScales) - 1];
        if (fullPassMs_ > 0)
            for (int s : kPreviewScales)
                if (fullPassMs_ / double(s * s) <= budgetMs) {
                    scale = s;
                    break;
                }
        restart(req, scale);
        addPasses(1);
        convert();
        return true;
    }
    if (!sameRequest || scale_ != 1) {
        if (interacting) return false;  // a preview of this very request is shown: wait until still
        restart(req, 1);
    }
    if (finished_) return false;
    // Still: add passes while the budget lasts (at least one a frame), up to the target.
    const auto start = Clock::now();
    do {
        addPasses(1);
    } while (render_->passes() < target && millisecondsSince(start) + fullPassMs_ <= budgetMs);
    finished_ = render_->passes() >= target;
    convert();
    return true;
}

global::GlobalSettings labGlobalSettings(const Scene& scene) {
    if (scene.global) return *scene.global;
    global::GlobalSettings s;
    s.shadows = true;
    s.bounces = global::kUnlimitedBounces;
    s.ambient = false;
    return s;
}

}  // namespace lightlab::lab
