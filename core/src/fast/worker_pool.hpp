#pragma once
// Persistent worker threads for the fast path: a frame is ~1000 spans of a few microseconds each,
// and starting threads per frame (core's parallelFor) costs more than some frames take.
// Between jobs a worker spins for a while before it sleeps: waking a sleeping thread goes through the
// kernel (and, in a virtual machine, often through the hypervisor), which was measured to cost a
// large part of a 4 ms frame; the lab and the benchmark shade frame after frame.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lightlab::fast {

class WorkerPool {
public:
    /// `threads` ≥ 1 workers in all, the calling thread included (threads − 1 are started).
    explicit WorkerPool(unsigned threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    unsigned size() const { return unsigned(threads_.size()) + 1; }

    /// Calls task(i, worker) for every i in [0, count), handed out kChunk indices at a time to
    /// whichever worker is free (worker 0 is the caller), with denormals flushed to zero
    /// (DenormalsAreZero). Returns when all are done; rethrows the first exception a task threw.
    void run(std::size_t count, const std::function<void(std::size_t, unsigned)>& task);

    /// Indices a worker takes at once. Each take is an atomic add on a counter all workers share,
    /// whose cache line then moves between the cores: one span at a time, ~1000 takes per frame
    /// cost S1 5 % and S1-directional 7 % of a two-thread frame (median frame times, 2026-12-15);
    /// four spans at a time still leave the workers within a few microseconds of each other at the end.
    static constexpr std::size_t kChunk = 4;

    /// How long an idle worker spins before it sleeps.
    static constexpr double kSpinSeconds = 0.002;

private:
    void workerLoop(unsigned worker);
    void participate(unsigned worker);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::atomic<std::size_t> generation_{0};
    std::atomic<bool> stopping_{false};
    std::atomic<unsigned> sleepers_{0};
    // The job in progress.
    std::size_t count_ = 0;
    std::atomic<std::size_t> next_{0};
    std::atomic<unsigned> busy_{0};
    const std::function<void(std::size_t, unsigned)>* task_ = nullptr;
    std::exception_ptr error_;
};

}  // namespace lightlab::fast
