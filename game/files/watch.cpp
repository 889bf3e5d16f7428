// FileWatcher: inotify on parent directories filtered by name, debounced; stat() polling as the fallback.
#include "files/watch.hpp"

#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kDirEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_MODIFY | IN_DELETE | IN_MOVED_FROM;

std::pair<std::string, std::string> split(const std::string& path) {
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    const fs::path p = ec ? fs::path(path) : abs.lexically_normal();
    const std::string dir = p.has_parent_path() ? p.parent_path().string() : std::string(".");
    return {dir, p.filename().string()};
}

}  // namespace

FileWatcher::FileWatcher(std::vector<std::string> paths, FileWatchOptions options) : options_(options) {
    if (!options_.forcePolling) openInotify();
    watch(std::move(paths));
}

FileWatcher::~FileWatcher() {
    if (fd_ >= 0) ::close(fd_);
}

void FileWatcher::openInotify() {
    fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
}

void FileWatcher::stamp(Watched& w) {
    struct stat st {};
    if (::stat(w.path.c_str(), &st) != 0) {
        w.mtimeNs = -1;
        w.size = -1;
        w.inode = 0;
        return;
    }
    w.mtimeNs = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    w.size = static_cast<std::int64_t>(st.st_size);
    w.inode = static_cast<std::uint64_t>(st.st_ino);
}

void FileWatcher::watch(std::vector<std::string> paths) {
    std::vector<Watched> next;
    for (const std::string& p : paths) {
        if (std::any_of(next.begin(), next.end(), [&](const Watched& w) { return w.path == p; })) continue;
        const auto old = std::find_if(files_.begin(), files_.end(), [&](const Watched& w) { return w.path == p; });
        if (old != files_.end()) {
            next.push_back(*old);
            continue;
        }
        Watched w;
        w.path = p;
        std::tie(w.dir, w.name) = split(p);
        stamp(w);
        next.push_back(std::move(w));
    }
    files_ = std::move(next);
    paths_.clear();
    for (const Watched& w : files_) paths_.push_back(w.path);
    if (fd_ < 0) return;
    // One inotify watch per directory; drop the ones no file needs any more.
    for (auto it = dirWatches_.begin(); it != dirWatches_.end();) {
        if (std::none_of(files_.begin(), files_.end(), [&](const Watched& w) { return w.dir == it->second; })) {
            ::inotify_rm_watch(fd_, it->first);
            it = dirWatches_.erase(it);
        } else {
            ++it;
        }
    }
    for (const Watched& w : files_) {
        if (std::any_of(dirWatches_.begin(), dirWatches_.end(), [&](const auto& d) { return d.second == w.dir; })) continue;
        const int wd = ::inotify_add_watch(fd_, w.dir.c_str(), kDirEvents);
        if (wd < 0) {
            // Out of watches, or a filesystem that cannot: poll everything instead.
            ::close(fd_);
            fd_ = -1;
            dirWatches_.clear();
            return;
        }
        dirWatches_.emplace_back(wd, w.dir);
    }
}

void FileWatcher::readEvents(Clock::time_point now) {
    alignas(inotify_event) char buf[16 * 1024];
    for (;;) {
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: nothing more for now
        for (ssize_t at = 0; at < n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
            if (e->mask & IN_Q_OVERFLOW) {  // events were lost: treat every file as touched
                for (Watched& w : files_) w.pending = true, w.lastEvent = now;
                continue;
            }
            const auto dir = std::find_if(dirWatches_.begin(), dirWatches_.end(), [&](const auto& d) { return d.first == e->wd; });
            if (dir == dirWatches_.end() || e->len == 0) continue;
            const std::string name(e->name);
            for (Watched& w : files_)
                if (w.dir == dir->second && w.name == name) {
                    w.pending = true;
                    w.lastEvent = now;
                }
        }
    }
}

void FileWatcher::pollStat(Clock::time_point now) {
    for (Watched& w : files_) {
        const std::int64_t mtime = w.mtimeNs, size = w.size;
        const std::uint64_t inode = w.inode;
        stamp(w);
        if (w.mtimeNs != mtime || w.size != size || w.inode != inode) {
            w.pending = true;
            w.lastEvent = now;
        }
    }
}

std::vector<std::string> FileWatcher::poll() {
    const Clock::time_point now = Clock::now();
    if (fd_ >= 0) readEvents(now);
    else pollStat(now);
    std::vector<std::string> out;
    for (Watched& w : files_)
        if (w.pending && now - w.lastEvent >= options_.debounce) {
            w.pending = false;
            out.push_back(w.path);
        }
    return out;
}

}  // namespace deixis::game
