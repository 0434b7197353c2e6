// The fast path's persistent worker threads (core/src/fast/worker_pool.hpp): every index of a job
// runs exactly once whatever the job's size against the chunk the workers take, jobs follow each
// other on the same threads, and a task's exception reaches the caller without losing the pool.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "worker_pool.hpp"

using lightlab::fast::WorkerPool;

TEST_CASE("worker pool: every index runs exactly once, on a valid worker", "[fast][pool]") {
    for (unsigned threads : {1u, 2u, 3u}) {
        WorkerPool pool(threads);
        REQUIRE(pool.size() == threads);
        // Sizes around the chunk (kChunk = 4) and a frame's ~1000 spans.
        for (std::size_t count : {std::size_t(0), std::size_t(1), WorkerPool::kChunk - 1, WorkerPool::kChunk,
                                  WorkerPool::kChunk + 1, std::size_t(1001)}) {
            std::vector<std::atomic<int>> calls(count);
            std::atomic<bool> badWorker{false};
            pool.run(count, [&](std::size_t i, unsigned worker) {
                calls[i].fetch_add(1);
                if (worker >= threads) badWorker = true;
            });
            INFO(threads << " threads, " << count << " indices");
            CHECK_FALSE(badWorker);
            int wrong = 0;
            for (const auto& c : calls) wrong += c.load() != 1;
            CHECK(wrong == 0);
        }
    }
}

TEST_CASE("worker pool: a task's exception reaches the caller, and the pool runs the next job", "[fast][pool]") {
    WorkerPool pool(2);
    CHECK_THROWS_AS(pool.run(100,
                             [](std::size_t i, unsigned) {
                                 if (i == 37) throw std::runtime_error("task 37");
                             }),
                    std::runtime_error);
    std::atomic<std::size_t> done{0};
    pool.run(100, [&](std::size_t, unsigned) { done.fetch_add(1); });
    CHECK(done == 100);
}
