// Persistent worker threads (worker_pool.hpp).
#include "worker_pool.hpp"

#include "kernel_interface.hpp"

namespace lightlab::fast {

WorkerPool::WorkerPool(unsigned threads) {
    if (threads < 1) threads = 1;
    threads_.reserve(threads - 1);
    for (unsigned w = 1; w < threads; ++w) threads_.emplace_back([this, w] { workerLoop(w); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
}

void WorkerPool::participate(unsigned worker) {
    kernel::DenormalsAreZero flush;
    for (;;) {
        const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
        if (i >= count_) return;
        try {
            (*task_)(i, worker);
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
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
        }
        participate(worker);
        {
            std::lock_guard lock(mutex_);
            if (--busy_ == 0) done_.notify_all();
        }
    }
}

void WorkerPool::run(std::size_t count, const std::function<void(std::size_t, unsigned)>& task) {
    if (count == 0) return;
    {
        std::lock_guard lock(mutex_);
        count_ = count;
        next_.store(0, std::memory_order_relaxed);
        task_ = &task;
        error_ = nullptr;
        busy_ = unsigned(threads_.size());
        ++generation_;
    }
    if (!threads_.empty()) wake_.notify_all();
    participate(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

}  // namespace lightlab::fast
