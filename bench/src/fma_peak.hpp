#pragma once
// The arithmetic bound of this machine, measured: fused multiply-adds per second on all threads,
// with the widest SIMD unit the fast path uses (bench/README.md, "arithmetic bound"); and the
// divider's rate for square roots and divisions ("divider bound").
#include <string>

namespace lightlab::bench {

struct FmaPeak {
    double flopsPerSecond = 0;  ///< 2 FLOP per lane per FMA, all threads together
    unsigned threads = 1;
    std::string target;  ///< the instruction set it ran on
};

FmaPeak measureFmaPeak(unsigned threads, double seconds);

/// The divider's throughput: exact vector square roots and divisions per second (in lanes), all
/// threads together. The fast path's exact variant needs a few per pixel (bench/README.md,
/// "divider bound"); on some cores they, not the FMAs, are the tighter limit.
struct DividerPeak {
    double sqrtLanesPerSecond = 0, divLanesPerSecond = 0;
    unsigned threads = 1;
    std::string target;
};

DividerPeak measureDividerPeak(unsigned threads, double seconds);

}  // namespace lightlab::bench
