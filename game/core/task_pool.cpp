// Fork-join pool for the NPC phases: one job per tick phase, split into parts, caller takes part 0.
#include "core/task_pool.hpp"

#include <algorithm>

namespace deixis::game {

namespace {

/// Pause instructions a waiting thread spins before it sleeps: about 50 us on current x86 cores
/// (PAUSE takes tens of cycles), longer than the gaps between a tick's jobs, short enough to give a
/// loaded machine its core back soon.
constexpr int kSpins = 4096;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
}

}  // namespace

TaskPool::TaskPool(int threads) {
    const int extra = std::clamp(threads, 1, 64) - 1;
    workers_.reserve(static_cast<std::size_t>(extra));
    for (int i = 0; i < extra; ++i) workers_.emplace_back([this, i] { work(i + 1); });
}

TaskPool::~TaskPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_.store(true, std::memory_order_release);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void TaskPool::run(const std::function<void(int)>& job) {
    if (workers_.empty()) {
        job(0);
        return;
    }
    // Every worker finished the last job before the last run() returned, so none reads job_ now.
    job_ = &job;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    {
        // Under the mutex, so that a worker deciding to sleep either sees the new generation or is
        // already waiting when notify_all comes.
        std::lock_guard<std::mutex> lock(mutex_);
        generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    job(0);
    for (int i = 0; i < kSpins && pending_.load(std::memory_order_acquire) != 0; ++i) relax();
    if (pending_.load(std::memory_order_acquire) != 0) {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }
}

void TaskPool::work(int part) {
    std::uint64_t seen = 0;
    for (;;) {
        std::uint64_t now = generation_.load(std::memory_order_acquire);
        for (int i = 0; i < kSpins && now == seen && !stop_.load(std::memory_order_relaxed); ++i) {
            relax();
            now = generation_.load(std::memory_order_acquire);
        }
        if (now == seen) {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] {
                return stop_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
            });
            now = generation_.load(std::memory_order_acquire);
        }
        if (stop_.load(std::memory_order_acquire)) return;
        seen = now;
        (*job_)(part);
        workerParts_.fetch_add(1, std::memory_order_relaxed);
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            // The caller may be between its last look at pending_ and its wait: taking the mutex orders
            // this notify after that wait has begun.
            { const std::lock_guard<std::mutex> lock(mutex_); }
            done_.notify_one();
        }
    }
}

std::uint64_t TaskPool::workerParts() const { return workerParts_.load(std::memory_order_relaxed); }

std::pair<int, int> TaskPool::range(int count, int part, int parts, int align) {
    if (parts <= 1) return {0, count};
    align = std::max(align, 1);
    const int units = (count + align - 1) / align;
    auto edge = [&](int p) { return std::min(count, static_cast<int>(static_cast<long long>(units) * p / parts) * align); };
    return {edge(part), edge(part + 1)};
}

}  // namespace deixis::game
