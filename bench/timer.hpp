// Benchmark clocks: wall time (std::chrono::steady_clock, the reported figure) and this thread's CPU time.
#pragma once

#include <chrono>
#include <ctime>
#include <vector>

namespace deixis::bench {

/// Both clocks at once. Wall time is what the targets are about; thread CPU time leaves out the time the
/// thread was descheduled, which tells a busy machine (2 shared cores) from a slow engine.
struct Stopwatch {
    std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
    double cpu0 = threadCpuNs();

    static double threadCpuNs() {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
    }
    double wallNs() const {
        return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - wall0).count();
    }
    double cpuNs() const { return threadCpuNs() - cpu0; }
};

/// Best (smallest) of several measurements, per clock.
struct Best {
    double wall = 1e300;
    double cpu = 1e300;
    void add(double wallNs, double cpuNs) {
        if (wallNs < wall) wall = wallNs;
        if (cpuNs < cpu) cpu = cpuNs;
    }
};

/// Best of several repetitions of a sequence of items (NPC ticks, ticks of all NPCs), item by item: the
/// figure is the sum of each item's fastest run. An item is short (milliseconds at most), so on a busy
/// machine most items get one undisturbed run, where a whole long pass rarely does.
struct ItemBest {
    std::vector<Best> items;
    explicit ItemBest(std::size_t n) : items(n) {}
    void add(std::size_t item, double wallNs, double cpuNs) { items[item].add(wallNs, cpuNs); }
    double wall() const {
        double sum = 0;
        for (const Best& b : items) sum += b.wall;
        return sum;
    }
    double cpu() const {
        double sum = 0;
        for (const Best& b : items) sum += b.cpu;
        return sum;
    }
};

/// Runs item(k) for k = 0..count-1, `repetitions` times over, timing each call: the best of each item.
template <class Item>
ItemBest timeEachItem(int count, int repetitions, Item&& item) {
    ItemBest best(static_cast<std::size_t>(count));
    for (int rep = 0; rep < repetitions; ++rep)
        for (int k = 0; k < count; ++k) {
            const Stopwatch sw;
            item(k);
            best.add(static_cast<std::size_t>(k), sw.wallNs(), sw.cpuNs());
        }
    return best;
}

}  // namespace deixis::bench
