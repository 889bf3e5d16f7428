// A small fork-join pool: the NPC phases split their NPCs into parts that run on the caller and workers.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace deixis::game {

/// `threads` workers in all, the calling thread included (1 = everything runs inline, no thread is made).
/// run(job) calls job(part) once for every part 0..threads()-1, part 0 on the caller, and returns when all
/// have finished. Jobs must write disjoint data; the simulation stays deterministic because no result
/// depends on which thread ran which part or in what order (see NpcSystem). Not reentrant.
///
/// A tick runs about seven jobs a few hundred microseconds apart. Sleeping on a condition variable
/// between them costs system calls at every hand-over (tens of microseconds each on a virtual machine),
/// so a worker first spins for a bounded number of pause instructions (about 50 us; no clock is read)
/// watching for the next job, and only then sleeps; the caller waits for the parts the same way.
class TaskPool {
public:
    explicit TaskPool(int threads);
    ~TaskPool();
    TaskPool(const TaskPool&) = delete;
    TaskPool& operator=(const TaskPool&) = delete;

    int threads() const { return static_cast<int>(workers_.size()) + 1; }
    void run(const std::function<void(int part)>& job);

    /// [begin, end) of part `part` of `count` items split into `parts` contiguous runs whose boundaries
    /// are multiples of `align` (so two parts never share a cache line of per-item bytes).
    static std::pair<int, int> range(int count, int part, int parts, int align = 64);

    /// Parts the worker threads (not the caller) have run so far: tests check that threads really ran.
    std::uint64_t workerParts() const;

private:
    void work(int part);

    std::vector<std::thread> workers_;
    std::mutex mutex_;                // only for sleeping and waking: the hand-over itself is the atomics
    std::condition_variable wake_;    // workers sleeping for the next generation
    std::condition_variable done_;    // the caller sleeping for the last part
    const std::function<void(int)>* job_ = nullptr;  // published by the release of generation_
    std::atomic<std::uint64_t> generation_{0};        // bumped per run(); workers run each generation once
    std::atomic<int> pending_{0};                     // workers still running the current job
    std::atomic<std::uint64_t> workerParts_{0};       // parts run by workers, ever
    std::atomic<bool> stop_{false};
};

}  // namespace deixis::game
