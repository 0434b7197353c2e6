#pragma once
// The estimator of docs/global.md: per pixel, the local model's direct light times visibility (E37)
// and the light from other surfaces by cosine-weighted diffuse paths with Russian roulette (E38),
// each path drawing from its pixel's and pass's own seed (E39).
#include <cstdint>
#include <vector>

#include "lightlab/global/global_settings.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/photometry/random.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::global::detail {

/// What a pixel's paths share: its surface point and the local model's terms there (computed once).
struct PixelContext {
    bool hit = false;
    Point3 x{0, 0, 0};
    Vec3 n{0, 0, 1};
    const Material* material = nullptr;
    ShadeResult local;                    ///< E16 at x, seen from the camera
    std::vector<double> fixedVisibility;  ///< V_j of the lights one shadow ray decides; < 0: sampled per path (area)
};

PixelContext preparePixel(const Scene&, const GlobalSettings&, const PixelHit&);

/// One path's contribution to the pixel.
struct PathSample {
    Color diffuseShadowed, specularShadowed;  ///< Σ_j V_j diffuse_j and Σ_j V_j specular_j at x (E37)
    Color directShadowed;                     ///< their sum
    Color indirect;  ///< r_d ∘ the light arriving at x from other surfaces along this path (E38)
};

/// One path. `visibility`, when given, receives V_j of this path per light.
PathSample samplePath(const Scene&, const GlobalSettings&, const PixelContext&, SampleSequence&,
                      std::vector<double>* visibility = nullptr);

/// The value the pixel's mean averages: (ambient) + direct + emission + indirect (E37), summed in the
/// order of the local model's total (E16) so that with every V_j = 1 and nothing else it is that
/// total bit for bit.
Color pathValue(const GlobalSettings&, const PixelContext&, const PathSample&);

/// The standard error of the mean of n samples from their sum and their sum of squares (E39): the
/// sample variance s² = (Σ v² − n m²) / (n − 1), then √(s² / n); 0 for fewer than two samples.
double standardErrorOfMean(double sum, double sumSquares, double n);

/// The seed of pixel (x, y) in pass `pass` (E39).
std::uint64_t pixelPassSeed(std::uint64_t seed, int x, int y, int pass);

}  // namespace lightlab::global::detail
