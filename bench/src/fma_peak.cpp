// Peak FMA throughput (fma_peak.hpp): 12 independent chains of vector FMAs per thread, enough to
// cover the FMA latency on every current core, compiled per instruction set like the fast path.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fma_peak.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::bench {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Runs `rounds` rounds of 12 FMAs on full vectors; returns the FLOP done (and keeps the result alive).
double FmaRounds(std::size_t rounds, float* sink) {
    const hn::ScalableTag<float> d;
    const auto b = hn::Set(d, 0.999999f), c = hn::Set(d, 1e-7f);
    auto a0 = hn::Set(d, 1.0f), a1 = hn::Set(d, 1.1f), a2 = hn::Set(d, 1.2f), a3 = hn::Set(d, 1.3f);
    auto a4 = hn::Set(d, 1.4f), a5 = hn::Set(d, 1.5f), a6 = hn::Set(d, 1.6f), a7 = hn::Set(d, 1.7f);
    auto a8 = hn::Set(d, 1.8f), a9 = hn::Set(d, 1.9f), a10 = hn::Set(d, 2.0f), a11 = hn::Set(d, 2.1f);
    for (std::size_t r = 0; r < rounds; ++r) {
        a0 = hn::MulAdd(a0, b, c); a1 = hn::MulAdd(a1, b, c); a2 = hn::MulAdd(a2, b, c); a3 = hn::MulAdd(a3, b, c);
        a4 = hn::MulAdd(a4, b, c); a5 = hn::MulAdd(a5, b, c); a6 = hn::MulAdd(a6, b, c); a7 = hn::MulAdd(a7, b, c);
        a8 = hn::MulAdd(a8, b, c); a9 = hn::MulAdd(a9, b, c); a10 = hn::MulAdd(a10, b, c); a11 = hn::MulAdd(a11, b, c);
    }
    const auto sum = hn::Add(hn::Add(hn::Add(a0, a1), hn::Add(a2, a3)),
                             hn::Add(hn::Add(hn::Add(a4, a5), hn::Add(a6, a7)), hn::Add(hn::Add(a8, a9), hn::Add(a10, a11))));
    *sink = hn::GetLane(sum);
    return double(rounds) * 12.0 * 2.0 * double(hn::Lanes(d));
}

const char* TargetNameHere() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::bench
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "fma_peak.hpp"

namespace lightlab::bench {

HWY_EXPORT(FmaRounds);
HWY_EXPORT(TargetNameHere);

FmaPeak measureFmaPeak(unsigned threads, double seconds) {
    FmaPeak peak;
    peak.threads = std::max(1u, threads);
    peak.target = HWY_DYNAMIC_DISPATCH(TargetNameHere)();
    const std::size_t rounds = 2'000'000;
    for (int trial = 0; trial < 3; ++trial) {
        std::vector<double> flops(peak.threads, 0);
        std::vector<float> sinks(peak.threads, 0);
        const auto t0 = std::chrono::steady_clock::now();
        auto work = [&](unsigned t) {
            const auto start = std::chrono::steady_clock::now();
            while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds)
                flops[t] += HWY_DYNAMIC_DISPATCH(FmaRounds)(rounds, &sinks[t]);
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < peak.threads; ++t) pool.emplace_back(work, t);
        work(0);
        for (auto& th : pool) th.join();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double total = 0;
        for (double f : flops) total += f;
        peak.flopsPerSecond = std::max(peak.flopsPerSecond, total / elapsed);
    }
    return peak;
}

}  // namespace lightlab::bench
#endif  // HWY_ONCE
