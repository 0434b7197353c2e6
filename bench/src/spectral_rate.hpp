#pragma once
// The spectral fast path's rate against RGB's, measured in pairs (docs/performance.md#spectral).
#include <string>

namespace lightlab::bench {

/// S1-spectral's pixel-light rate divided by S1's, fast exact path, from `rounds` rounds of
/// A B B A frames (A = S1, B = S1-spectral; the same geometry and pixel count): each round's ratio is
/// (t_A1 + t_A2) / (t_B1 + t_B2), so a load that drifts during the round affects both alike.
struct PairedRate {
    int rounds = 0;
    double median = 0, lowerQuartile = 0, upperQuartile = 0;     ///< spectral rate / RGB rate
    double rgbSecondsPerFrame = 0, spectralSecondsPerFrame = 0;  ///< medians over all the round's samples
    double rgbPlanSeconds = 0, spectralPlanSeconds = 0;  ///< of that: the frame's set-up (plan, palette), medians
};

/// Times S1.json and S1-spectral.json of `benchDir` at size × size (0: the scenes' own size),
/// `minSampleSeconds` per timed sample.
PairedRate measureSpectralRate(const std::string& benchDir, int size, unsigned threads, int rounds,
                               double minSampleSeconds);

}  // namespace lightlab::bench
