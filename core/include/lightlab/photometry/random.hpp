#pragma once
/// \file random.hpp
/// A small, fixed pseudo-random sequence for the sampling estimators: the same seed gives the same
/// numbers on every machine (SplitMix64, Steele et al. 2014), so images and tests are reproducible.
#include <cstdint>

namespace lightlab {

/// SplitMix64's finaliser: nearby inputs (seeds s and s + 1, neighbouring pixels) give unrelated outputs.
constexpr std::uint64_t splitMix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

class SampleSequence {
public:
    /// The start is the seed scrambled: SplitMix64 walks its state in fixed steps, so seeds s and s + 1
    /// used directly would give the same numbers shifted by one (correlated trials).
    explicit SampleSequence(std::uint64_t seed) : state_(splitMix64(seed ^ 0x2545F4914F6CDD1Dull)) {}
    /// The next number, uniform in [0, 1) (53 random bits).
    double next() { return double(splitMix64(state_ += 0x9E3779B97F4A7C15ull) >> 11) * 0x1.0p-53; }

private:
    std::uint64_t state_;
};

}  // namespace lightlab
