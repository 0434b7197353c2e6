// Peak FMA throughput (fma_peak.hpp): 12 independent chains of vector FMAs per thread, enough to
// cover the FMA latency on every current core, compiled per instruction set like the fast path;
// and the divider's throughput for square roots and divisions, 8 chains each.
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
        a0 = hn::MulAdd(a0, b, c);
        a1 = hn::MulAdd(a1, b, c);
        a2 = hn::MulAdd(a2, b, c);
        a3 = hn::MulAdd(a3, b, c);
        a4 = hn::MulAdd(a4, b, c);
        a5 = hn::MulAdd(a5, b, c);
        a6 = hn::MulAdd(a6, b, c);
        a7 = hn::MulAdd(a7, b, c);
        a8 = hn::MulAdd(a8, b, c);
        a9 = hn::MulAdd(a9, b, c);
        a10 = hn::MulAdd(a10, b, c);
        a11 = hn::MulAdd(a11, b, c);
    }
    const auto sum =
        hn::Add(hn::Add(hn::Add(a0, a1), hn::Add(a2, a3)),
                hn::Add(hn::Add(hn::Add(a4, a5), hn::Add(a6, a7)), hn::Add(hn::Add(a8, a9), hn::Add(a10, a11))));
    *sink = hn::GetLane(sum);
    return double(rounds) * 12.0 * 2.0 * double(hn::Lanes(d));
}

/// Runs `rounds` rounds of 8 square roots (kind 0) or 8 divisions (kind 1) on full vectors, in 8
/// independent chains so that the divider's throughput, not its latency, is measured. Returns the
/// lanes done. (√ of values near 1 stays near 1, 1.0000001 / a alternates: no denormals, no ∞.)
double DividerRounds(std::size_t rounds, int kind, float* sink) {
    const hn::ScalableTag<float> d;
    const auto b = hn::Set(d, 1.0000001f);
    auto a0 = hn::Set(d, 1.5f), a1 = hn::Set(d, 1.6f), a2 = hn::Set(d, 1.7f), a3 = hn::Set(d, 1.8f);
    auto a4 = hn::Set(d, 1.9f), a5 = hn::Set(d, 2.0f), a6 = hn::Set(d, 2.1f), a7 = hn::Set(d, 2.2f);
    if (kind == 0) {
        for (std::size_t r = 0; r < rounds; ++r) {
            a0 = hn::Sqrt(a0);
            a1 = hn::Sqrt(a1);
            a2 = hn::Sqrt(a2);
            a3 = hn::Sqrt(a3);
            a4 = hn::Sqrt(a4);
            a5 = hn::Sqrt(a5);
            a6 = hn::Sqrt(a6);
            a7 = hn::Sqrt(a7);
        }
    } else {
        for (std::size_t r = 0; r < rounds; ++r) {
            a0 = hn::Div(b, a0);
            a1 = hn::Div(b, a1);
            a2 = hn::Div(b, a2);
            a3 = hn::Div(b, a3);
            a4 = hn::Div(b, a4);
            a5 = hn::Div(b, a5);
            a6 = hn::Div(b, a6);
            a7 = hn::Div(b, a7);
        }
    }
    const auto sum = hn::Add(hn::Add(hn::Add(a0, a1), hn::Add(a2, a3)), hn::Add(hn::Add(a4, a5), hn::Add(a6, a7)));
    *sink = hn::GetLane(sum);
    return double(rounds) * 8.0 * double(hn::Lanes(d));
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
HWY_EXPORT(DividerRounds);
HWY_EXPORT(TargetNameHere);

namespace {

/// The best of three trials of `seconds` each: units of work per second on `threads` threads
/// together, each thread calling work(sink) (which returns the units it did) until the time is up.
template <class Work> double bestRate(unsigned threads, double seconds, const Work& work) {
    double best = 0;
    for (int trial = 0; trial < 3; ++trial) {
        std::vector<double> done(threads, 0);
        std::vector<float> sinks(threads, 0);
        const auto t0 = std::chrono::steady_clock::now();
        auto run = [&](unsigned t) {
            const auto start = std::chrono::steady_clock::now();
            while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds)
                done[t] += work(&sinks[t]);
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
        run(0);
        for (auto& th : pool) th.join();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double total = 0;
        for (double x : done) total += x;
        best = std::max(best, total / elapsed);
    }
    return best;
}

}  // namespace

FmaPeak measureFmaPeak(unsigned threads, double seconds) {
    FmaPeak peak;
    peak.threads = std::max(1u, threads);
    peak.target = HWY_DYNAMIC_DISPATCH(TargetNameHere)();
    peak.flopsPerSecond =
        bestRate(peak.threads, seconds, [](float* sink) { return HWY_DYNAMIC_DISPATCH(FmaRounds)(2'000'000, sink); });
    return peak;
}

DividerPeak measureDividerPeak(unsigned threads, double seconds) {
    DividerPeak peak;
    peak.threads = std::max(1u, threads);
    peak.target = HWY_DYNAMIC_DISPATCH(TargetNameHere)();
    peak.sqrtLanesPerSecond = bestRate(
        peak.threads, seconds, [](float* sink) { return HWY_DYNAMIC_DISPATCH(DividerRounds)(200'000, 0, sink); });
    peak.divLanesPerSecond = bestRate(
        peak.threads, seconds, [](float* sink) { return HWY_DYNAMIC_DISPATCH(DividerRounds)(200'000, 1, sink); });
    return peak;
}

}  // namespace lightlab::bench
#endif  // HWY_ONCE
