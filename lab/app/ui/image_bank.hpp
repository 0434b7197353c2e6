#pragma once
/// \file image_bank.hpp
/// The lab's images by name ("main", "term.diffuse", "table.1.specular", "compare.a", ...). Panels
/// ask for the images they show during the frame; after the UI is built, process() renders the
/// requested ones in priority order within the frame's budget and uploads what changed. Images no
/// panel asked for cost nothing.
#include <map>
#include <string>

#include "app/ui/gpu_texture.hpp"
#include "app/views/progressive_image.hpp"

namespace lightlab::lab {

struct ManagedImage {
    ProgressiveImage image;
    ui::GpuTexture texture;
    RenderRequest request;
    int priority = 0;        ///< lower first
    bool requested = false;  ///< asked for this frame
};

class ImageBank {
public:
    /// Ask for an image this frame; returns it (its texture holds the last uploaded pixels).
    ManagedImage& request(const std::string& name, const RenderRequest&, int priority);
    ManagedImage* find(const std::string& name);
    const ManagedImage* find(const std::string& name) const;
    /// Render the requested images: within budgetMs (interactive) or to completion (complete = true).
    void process(bool interacting, double budgetMs, bool complete);
    /// Forget this frame's requests.
    void endFrame();
    /// Whether every requested image is at full resolution.
    bool allRefined() const;

private:
    std::map<std::string, ManagedImage> images_;
};

}  // namespace lightlab::lab
