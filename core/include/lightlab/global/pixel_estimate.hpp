#pragma once
/// \file pixel_estimate.hpp
/// One pixel beyond the local model, term by term (for `lightlab shade` and the lab's inspector):
/// the local direct light, the same with shadows, each light's visibility and the light from other
/// surfaces with its standard error (E35-E39, docs/global.md).
#include <vector>

#include "lightlab/global/global_settings.hpp"
#include "lightlab/scene.hpp"

namespace lightlab::global {

struct GlobalPixel {
    bool hit = false;      ///< whether the pixel sees an object (else every term is 0)
    Color direct;          ///< Σ_j (diffuse_j + specular_j) of the local model (E16 without ambient)
    Color directShadowed;  ///< Σ_j V_j (diffuse_j + specular_j) (E37)
    std::vector<double>
        visibility;          ///< V_j per light in file order, in [0, 1] (area lights: the mean over the samples)
    Color indirect;          ///< r_d ∘ light arriving from other surfaces, the mean over the paths (E37, E38)
    Color indirectStdError;  ///< its standard error per channel (E39)
    Color ambient;           ///< r_d ∘ I_a, counted in `total` only when the settings keep it
    Color emission;          ///< L_e, the furnace's surface emission (E40)
    Color total;             ///< emission + (ambient) + directShadowed + indirect: the pixel's estimate
    Color totalStdError;     ///< its standard error per channel
    int samples = 0;         ///< paths summed
};

/// The pixel (x, y) of the scene's image (scene.width × scene.height, (0, 0) top-left) from `samples`
/// paths, with the seeds of passes 0 .. samples / settings.samples (the same paths a ProgressiveRender
/// of that many passes sums, docs/global.md#seeds). Throws std::invalid_argument for a pixel outside
/// the image, samples < 1 or invalid settings.
GlobalPixel estimatePixel(const Scene&, const GlobalSettings&, int x, int y, int samples);
/// The same for an image of width × height pixels (the lab's view size).
GlobalPixel estimatePixel(const Scene&, const GlobalSettings&, int x, int y, int samples, int width, int height);

}  // namespace lightlab::global
