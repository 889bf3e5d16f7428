// Fork-join pool for the NPC phases: one job per tick phase, split into parts, caller takes part 0.
#include "core/task_pool.hpp"

#include <algorithm>

namespace deixis::game {

TaskPool::TaskPool(int threads) {
    const int extra = std::clamp(threads, 1, 64) - 1;
    workers_.reserve(static_cast<std::size_t>(extra));
    for (int i = 0; i < extra; ++i) workers_.emplace_back([this, i] { work(i + 1); });
}

TaskPool::~TaskPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void TaskPool::run(const std::function<void(int)>& job) {
    if (workers_.empty()) {
        job(0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &job;
        pending_ = static_cast<int>(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    job(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    job_ = nullptr;
}

void TaskPool::work(int part) {
    std::uint64_t seen = 0;
    for (;;) {
        const std::function<void(int)>* job = nullptr;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
        }
        (*job)(part);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            --pending_;
            ++workerParts_;
        }
        done_.notify_one();
    }
}

std::uint64_t TaskPool::workerParts() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return workerParts_;
}

std::pair<int, int> TaskPool::range(int count, int part, int parts, int align) {
    if (parts <= 1) return {0, count};
    align = std::max(align, 1);
    const int units = (count + align - 1) / align;
    auto edge = [&](int p) { return std::min(count, static_cast<int>(static_cast<long long>(units) * p / parts) * align); };
    return {edge(part), edge(part + 1)};
}

}  // namespace deixis::game
