#pragma once
/// \file progressive_render.hpp
/// A progressively refined image beyond the local model: each pass adds `samples` paths per pixel
/// (E38); the mean and its standard error (E39) are available after every pass.
#include <cstdint>
#include <vector>

#include "lightlab/global/global_settings.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::global {

class ProgressiveRender {
public:
    /// The scene's image size (scene.width × scene.height). The scene and settings are copied:
    /// changing the caller's scene afterwards does not change this render (make a new one, or reset()).
    /// Throws std::invalid_argument for invalid settings.
    ProgressiveRender(const Scene&, const GlobalSettings&);
    /// Another image size (the lab's view).
    ProgressiveRender(const Scene&, const GlobalSettings&, int width, int height);

    /// Adds n passes on all cores (lightlab/parallel.hpp). Pixel (x, y) in pass k draws from its own
    /// seed (E39), so the image is the same for any number of threads.
    void addPasses(int n);
    int passes() const { return passes_; }
    int width() const { return hits_.width; }
    int height() const { return hits_.height; }
    /// Per pixel, row-major, linear (before the display step); background pixels hold the background.
    const std::vector<Color>& mean() const { return mean_; }
    /// The standard error of each pixel's mean, per channel (0 before two paths; 0 for background).
    std::vector<Color> standardError() const;
    /// Back to zero passes (same scene, settings and size).
    void reset();

    /// What the camera sees (for the display step: toRgba8 in lightlab/render.hpp).
    const HitBuffer& hits() const { return hits_; }
    const GlobalSettings& settings() const { return settings_; }
    /// Threads for addPasses (0: workerThreadCount()).
    void setThreadCount(unsigned threads) { threads_ = threads; }

private:
    Scene scene_;
    GlobalSettings settings_;
    HitBuffer hits_;
    std::vector<Color> mean_, sum_, sumSquares_;
    int passes_ = 0;
    unsigned threads_ = 0;
};

}  // namespace lightlab::global
