// The re-check loop of the check commands: a FileWatcher polled ten times a second.
#include "app/check_watch.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "app/signals.hpp"
#include "files/watch.hpp"

namespace deixis::app {

int recheckOnSave(const std::vector<std::string>& files, const std::function<int(const std::string&)>& check) {
    installStopSignals();
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // one line per result, as it happens, even into a pipe
    game::FileWatcher watcher(files);
    for (const std::string& f : files) check(f);
    std::printf("watching %zu file%s (%s); Ctrl-C stops\n", files.size(), files.size() == 1 ? "" : "s",
                watcher.usingInotify() ? "inotify" : "polling");
    while (!stopRequested()) {
        for (const std::string& f : watcher.poll()) check(f);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return 0;
}

}  // namespace deixis::app
