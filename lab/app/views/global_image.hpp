#pragma once
/// \file global_image.hpp
/// One image beyond the local model (docs/global.md): core's ProgressiveRender of the scene with its
/// shadows and diffuse interreflection, refined pass by pass within each frame's time budget. While
/// the scene is being changed (a light dragged) it starts again at a reduced resolution, so one pass
/// fits the frame; when still, it restarts at full resolution and adds passes up to a target.
/// The lab computes nothing of the light transport itself: every value is ProgressiveRender's.
#include <cstdint>
#include <memory>
#include <vector>

#include "lightlab/global/global_settings.hpp"
#include "lightlab/global/progressive_render.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::lab {

struct GlobalRequest {
    const Scene* scene = nullptr;
    global::GlobalSettings settings;
    int width = 0, height = 0;  ///< full resolution
    std::uint64_t key = 0;      ///< changes whenever the scene or the settings change
    int targetPasses = 16;      ///< stop refining here (each pass is `settings.samples` paths per pixel)
};

class GlobalImage {
public:
    GlobalImage();
    ~GlobalImage();
    GlobalImage(GlobalImage&&) noexcept;
    GlobalImage& operator=(GlobalImage&&) noexcept;

    /// Work toward the request for about budgetMs (at least one pass). `interacting`: the scene is
    /// being changed now (restart at reduced resolution). `complete`: finish the target passes at
    /// full resolution now, however long it takes. Returns true when the pixels changed.
    bool update(const GlobalRequest&, bool interacting, double budgetMs, bool complete);

    int width() const { return width_; }
    int height() const { return height_; }
    /// The 8-bit pixels after the scene's display step (E18, E19), width × height.
    const std::vector<std::uint8_t>& rgba() const { return rgba_; }
    /// Core's mean before the display step (linear), width × height row-major.
    const std::vector<Color>& linear() const;
    /// The mean standard error over the image's pixels and channels (0 before the second pass).
    double meanStandardError() const;
    int passes() const;
    /// 1 at full resolution, k while previewing at 1/k.
    int scale() const { return scale_; }
    /// Whether the image is at full resolution with the target's passes for the last request.
    bool finished() const { return finished_; }
    bool matches(const GlobalRequest& r) const {
        return render_ && key_ == r.key && fullWidth_ == r.width && fullHeight_ == r.height;
    }
    std::uint64_t version() const { return version_; }
    /// Milliseconds one pass took at full resolution (measured, or estimated from the preview).
    double passMilliseconds() const { return fullPassMs_; }
    /// The scene the image is rendered from (its width and height are the image's).
    const Scene* renderedScene() const { return scene_.get(); }

private:
    void restart(const GlobalRequest&, int scale);
    void addPasses(int n);
    void convert();

    std::unique_ptr<Scene> scene_;  // a copy at the rendered resolution (the local scene of fitAmbient)
    std::unique_ptr<global::ProgressiveRender> render_;
    std::uint64_t key_ = 0;
    int fullWidth_ = 0, fullHeight_ = 0;
    int width_ = 0, height_ = 0, scale_ = 1;
    bool finished_ = false;
    std::vector<std::uint8_t> rgba_;
    std::uint64_t version_ = 0;
    double fullPassMs_ = -1;        // unknown until measured
    double meanStandardError_ = 0;  // of the pixels shown, worked out when they change
};

/// The settings of the lab's switch for a scene: its own `global` object when it has one, else
/// shadows and unlimited bounces (the full reference) without the ambient term.
global::GlobalSettings labGlobalSettings(const Scene&);

}  // namespace lightlab::lab
