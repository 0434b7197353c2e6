// Persistent worker threads (worker_pool.hpp).
#include "worker_pool.hpp"

#include <algorithm>
#include <chrono>

#include "kernel_interface.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define LIGHTLAB_PAUSE() _mm_pause()
#elif defined(__aarch64__)
#define LIGHTLAB_PAUSE() __asm__ volatile("yield")
#else
#define LIGHTLAB_PAUSE() std::this_thread::yield()
#endif

namespace lightlab::fast {

namespace {
/// Spins until done() or kSpinSeconds pass; true when done() became true.
template <class Done> bool spinUntil(Done&& done) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0;; ++k) {
        if (done()) return true;
        LIGHTLAB_PAUSE();
        if ((k & 255) == 255 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > WorkerPool::kSpinSeconds)
            return false;
    }
}
}  // namespace

WorkerPool::WorkerPool(unsigned threads) {
    if (threads < 1) threads = 1;
    threads_.reserve(threads - 1);
    for (unsigned w = 1; w < threads; ++w) threads_.emplace_back([this, w] { workerLoop(w); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_.store(true);
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
}

void WorkerPool::participate(unsigned worker) {
    kernel::DenormalsAreZero flush;
    for (;;) {
        const std::size_t first = next_.fetch_add(kChunk, std::memory_order_relaxed);
        if (first >= count_) return;
        try {
            const std::size_t end = std::min(count_, first + kChunk);
            for (std::size_t i = first; i < end; ++i) (*task_)(i, worker);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            next_.store(count_, std::memory_order_relaxed);  // stop handing out work
        }
    }
}

void WorkerPool::workerLoop(unsigned worker) {
    std::size_t seen = 0;
    for (;;) {
        auto jobOrStop = [&] {
            return stopping_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
        };
        if (!spinUntil(jobOrStop)) {
            std::unique_lock lock(mutex_);
            sleepers_.fetch_add(1);
            wake_.wait(lock, jobOrStop);
            sleepers_.fetch_sub(1);
        }
        if (stopping_.load(std::memory_order_acquire)) return;
        seen = generation_.load(std::memory_order_acquire);
        participate(worker);
        if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard lock(mutex_);
            done_.notify_all();
        }
    }
}

void WorkerPool::run(std::size_t count, const std::function<void(std::size_t, unsigned)>& task) {
    if (count == 0) return;
    count_ = count;
    task_ = &task;
    error_ = nullptr;
    next_.store(0, std::memory_order_relaxed);
    busy_.store(unsigned(threads_.size()), std::memory_order_relaxed);
    {
        // Publishing the job under the lock: a worker about to sleep either sees the new generation
        // or is already waiting and gets the notification.
        std::lock_guard lock(mutex_);
        generation_.fetch_add(1, std::memory_order_release);
    }
    if (sleepers_.load() > 0) wake_.notify_all();
    participate(0);
    auto allDone = [&] { return busy_.load(std::memory_order_acquire) == 0; };
    if (!spinUntil(allDone)) {
        std::unique_lock lock(mutex_);
        done_.wait(lock, allDone);
    }
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

}  // namespace lightlab::fast
