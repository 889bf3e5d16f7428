// The re-check loop of the check commands: a FileWatcher polled twenty times a second.
#include "check_watch.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "signals.hpp"
#include "deixis/ai/diagnostic.hpp"
#include "files/watch.hpp"

namespace deixis::app {

namespace {

/// Every file of every result, each once, in the order first named.
std::vector<std::string> unionOf(const std::vector<CheckResult>& results) {
    std::vector<std::string> all;
    for (const CheckResult& r : results)
        for (const std::string& f : r.files)
            if (std::find(all.begin(), all.end(), f) == all.end()) all.push_back(f);
    return all;
}

}  // namespace

std::string watchingLine(const game::FileWatcher& watcher) {
    const std::size_t n = watcher.paths().size();
    return "watching " + std::to_string(n) + " file" + (n == 1 ? "" : "s") + " (" + (watcher.usingInotify() ? "inotify" : "polling") + ")";
}

int recheckOnSave(const std::vector<std::string>& targets, const std::function<CheckResult(const std::string&)>& check) {
    installStopSignals();
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // one line per result, as it happens, even into a pipe
    std::vector<CheckResult> results;
    for (const std::string& t : targets) {
        results.push_back(check(t));
        if (results.back().files.empty()) results.back().files.push_back(t);
    }
    game::FileWatcher watcher(unionOf(results));
    std::printf("%s; Ctrl-C stops\n", watchingLine(watcher).c_str());
    while (!stopRequested()) {
        const std::vector<std::string> saved = watcher.poll();
        if (!saved.empty()) {
            // Each target whose result depends on a saved file is checked again, once per batch of saves.
            for (std::size_t i = 0; i < targets.size(); ++i) {
                const std::vector<std::string>& files = results[i].files;
                const bool touched = std::any_of(saved.begin(), saved.end(), [&](const std::string& s) {
                    return std::find(files.begin(), files.end(), s) != files.end();
                });
                if (!touched) continue;
                for (const std::string& s : saved)
                    if (s != targets[i] && std::find(files.begin(), files.end(), s) != files.end())
                        std::printf("%s saved: checking %s again\n", ai::printable(s).c_str(), ai::printable(targets[i]).c_str());
                results[i] = check(targets[i]);
                if (results[i].files.empty()) results[i].files.push_back(targets[i]);
            }
            // A level may name other brains now.
            if (std::vector<std::string> all = unionOf(results); all != watcher.paths()) {
                watcher.watch(std::move(all));
                std::printf("%s\n", watchingLine(watcher).c_str());
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return 0;
}

}  // namespace deixis::app
