// Watching files for saves, whichever way an editor saves them: inotify on the parent directories, or polling.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace deixis::game {

/// Settings of a FileWatcher (Box2D-style definition struct).
struct FileWatchOptions {
    /// A file is reported once it has been quiet this long after its last change: an editor that
    /// truncates and then writes (VS Code) or writes a temporary file and renames it over (vim) makes
    /// several events per save, and a half-written file must never be read. Usually 100..200 ms.
    std::chrono::milliseconds debounce{150};
    /// Poll mtime, size and inode instead of using inotify (what happens anyway where inotify fails,
    /// e.g. no more watches, or a filesystem without it).
    bool forcePolling = false;
};

/// Reports the watched files that changed. Watches each file's parent directory, not the file itself:
/// a watch on the file dies at the first save by rename (its inode is replaced), while the directory
/// keeps seeing IN_MOVED_TO (rename saves) and IN_CLOSE_WRITE (in-place saves). Events for other names
/// in the directory are ignored. Reading the clock here is fine: this is the app's loop, not a tick.
class FileWatcher {
public:
    explicit FileWatcher(std::vector<std::string> paths, FileWatchOptions options = {});
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    /// Replaces the set of watched files (a reloaded level may name other brains). Changes pending on
    /// files still watched are kept.
    void watch(std::vector<std::string> paths);
    /// Non-blocking: the watched files that changed and have been quiet for the debounce time since,
    /// each once, in the order they were given to watch().
    std::vector<std::string> poll();
    /// Whether inotify is in use (false: polling).
    bool usingInotify() const { return fd_ >= 0; }
    const std::vector<std::string>& paths() const { return paths_; }

private:
    using Clock = std::chrono::steady_clock;
    struct Watched {
        std::string path;   // as given
        std::string dir;    // its parent directory
        std::string name;   // its file name
        bool pending = false;
        Clock::time_point lastEvent;
        // Polling state: what the file looked like when last checked.
        std::int64_t mtimeNs = -1, size = -1;
        std::uint64_t inode = 0;
    };
    void openInotify();
    void readEvents(Clock::time_point now);
    void pollStat(Clock::time_point now);
    static void stamp(Watched& w);

    FileWatchOptions options_;
    std::vector<std::string> paths_;
    std::vector<Watched> files_;
    std::vector<std::pair<int, std::string>> dirWatches_;  // inotify watch descriptor -> directory
    int fd_ = -1;
};

}  // namespace deixis::game
