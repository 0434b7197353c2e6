#pragma once
// The arithmetic bound of this machine, measured: fused multiply-adds per second on all threads,
// with the widest SIMD unit the fast path uses (bench/README.md, "arithmetic bound").
#include <string>

namespace lightlab::bench {

struct FmaPeak {
    double flopsPerSecond = 0;  ///< 2 FLOP per lane per FMA, all threads together
    unsigned threads = 1;
    std::string target;         ///< the instruction set it ran on
};

FmaPeak measureFmaPeak(unsigned threads, double seconds);

}  // namespace lightlab::bench
