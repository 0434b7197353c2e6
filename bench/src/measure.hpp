#pragma once
// Timing (medians of repeated samples) and accuracy against the double reference.
#include <cstdint>
#include <functional>
#include <vector>

#include "lightlab/hit_buffer.hpp"

namespace lightlab::bench {

struct Timing {
    double medianSeconds = 0;  ///< per frame: the median over the samples
    double minSeconds = 0;
    int samples = 0;
    int framesPerSample = 1;
};

/// Times frame(): one warm-up call (unless warmUp is false), then `samples` samples, each as many
/// frames as fill minSampleSeconds (at least one); a sample's time is its average per frame.
Timing timeFrames(const std::function<void()>& frame, int samples, double minSampleSeconds, bool warmUp = true);

/// Pixels where float cannot decide a spot's cone test: some enabled spot's cone edge passes within
/// 1e-6 (in cos α, computed in double) of the point (bench/README.md). 1 = edge pixel.
std::vector<std::uint8_t> coneEdgePixels(const Scene&, const HitBuffer&);

struct Accuracy {
    double maxAbsError = 0;      ///< linear, per channel, over covered pixels off the cone edges
    double rmsError = 0;         ///< same pixels and channels
    int maxLevelDiff = 0;        ///< 8-bit, after the display step, same pixels
    std::size_t edgePixels = 0;  ///< counted apart
    int edgeMaxLevelDiff = 0;
};

/// Compares an image (linear and 8-bit) with the reference's.
Accuracy measureAccuracy(const HitBuffer&, const std::vector<std::uint8_t>& edges,
                         const std::vector<Color>& referenceLinear, const std::vector<std::uint8_t>& referenceRgba,
                         const std::vector<Color>& linear, const std::vector<std::uint8_t>& rgba);

}  // namespace lightlab::bench
