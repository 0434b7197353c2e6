#pragma once
/// \file ambient_fit.hpp
/// "How much ambient?": the ambient intensity I_a that makes the local model closest to a global
/// image over the visible surfaces (E41), a closed-form least-squares fit.
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab::global {

struct AmbientFit {
    Color ambient;                      ///< the fitted I_a per channel (>= 0)
    double rmsError = 0;                ///< RMS over the visible pixels and channels of local(with I_a) − global
    double rmsErrorWithoutAmbient = 0;  ///< the same with I_a = 0
    int pixels = 0;                     ///< visible pixels used
};

/// The local scene is rendered by the explained path at its own size (scene.width × scene.height,
/// whatever its `global` and `ambient`); `globalImage` holds the global image of that size, row-major
/// (ProgressiveRender::mean()). Per channel c, with a_i = r_d,c of pixel i, b_i = the local image
/// without ambient and g_i the global image: I_a,c = max(0, Σ a_i (g_i − b_i) / Σ a_i²) (E41).
/// Throws std::invalid_argument when the image's size does not match.
AmbientFit fitAmbient(const Scene& local, const std::vector<Color>& globalImage);

}  // namespace lightlab::global
