// `level check --watch` and `brain check --watch`: check every file, then again on every save.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace deixis::game {
class FileWatcher;
}

namespace deixis::app {

/// What checking one file found: its exit code, and every file the result depends on (the checked file
/// first; a level's tilesets and brains after it), so that a save of any of them checks it again.
struct CheckResult {
    int exitCode = 0;
    std::vector<std::string> files;
};

/// Runs `check` on every target, then, until SIGINT or SIGTERM, again on each target one of whose files
/// was saved (debounced, whichever way the editor saves). Each check prints its own result. Returns 0 on
/// a clean stop.
int recheckOnSave(const std::vector<std::string>& targets, const std::function<CheckResult(const std::string&)>& check);

/// "watching 3 files (inotify)": what a watch says when it starts and when its set of files changes.
std::string watchingLine(const game::FileWatcher& watcher);

}  // namespace deixis::app
