#include "lightlab/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

namespace lightlab {

unsigned workerThreadCount() {
    if (const char* env = std::getenv("LIGHTLAB_THREADS")) {
        const int n = std::atoi(env);
        if (n >= 1) return unsigned(n);
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

void parallelFor(std::size_t count, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& body,
                 unsigned threads) {
    if (count == 0) return;
    grain = std::max<std::size_t>(1, grain);
    if (threads == 0) threads = workerThreadCount();
    const std::size_t chunks = (count + grain - 1) / grain;
    threads = unsigned(std::min<std::size_t>(threads, chunks));
    if (threads <= 1) {
        body(0, count);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (;;) {
            const std::size_t begin = next.fetch_add(grain);
            if (begin >= count) return;
            body(begin, std::min(count, begin + grain));
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
}

}  // namespace lightlab
