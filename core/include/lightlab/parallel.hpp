#pragma once
/// \file parallel.hpp
/// A minimal parallel-for over index ranges on all cores (std::thread; no global pool, no state).
#include <cstddef>
#include <functional>

namespace lightlab {

/// The number of worker threads to use: hardware_concurrency, or $LIGHTLAB_THREADS if set (≥ 1).
unsigned workerThreadCount();

/// Calls body(begin, end) on disjoint chunks covering [0, count), spread over `threads` threads
/// (0 = workerThreadCount()). Chunks are handed out dynamically, `grain` indices at a time.
void parallelFor(std::size_t count, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& body,
                 unsigned threads = 0);

}  // namespace lightlab
