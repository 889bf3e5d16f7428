// Test helpers that drive real processes: a child with captured output, an Xvfb display, xdotool keys.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_spawn.hpp"

namespace deixis::testing {

/// A child process whose stdout and stderr are read as they come (non-blocking pipes).
class Child {
public:
    Child(const std::vector<std::string>& argv, const std::string& workdir) {
        int out[2], err[2];
        if (pipe(out) != 0 || pipe(err) != 0) return;
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, out[1], 1);
        posix_spawn_file_actions_adddup2(&fa, err[1], 2);
        posix_spawn_file_actions_addclose(&fa, out[0]);
        posix_spawn_file_actions_addclose(&fa, err[0]);
        posix_spawn_file_actions_addchdir_np(&fa, workdir.c_str());
        std::vector<char*> args = detail::cArgs(argv);
        if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
        posix_spawn_file_actions_destroy(&fa);
        close(out[1]);
        close(err[1]);
        outFd_ = out[0];
        errFd_ = err[0];
        fcntl(outFd_, F_SETFL, O_NONBLOCK);
        fcntl(errFd_, F_SETFL, O_NONBLOCK);
    }
    ~Child() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        if (outFd_ >= 0) close(outFd_);
        if (errFd_ >= 0) close(errFd_);
    }
    bool started() const { return pid_ > 0; }

    /// Waits until stdout (or stderr) has a line matching `re` that was not matched before; returns it.
    std::optional<std::string> waitFor(const std::string& re, bool onStderr = false, double seconds = 20) {
        const std::regex pattern(re);
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        std::size_t& from = onStderr ? errSeen_ : outSeen_;
        for (;;) {
            drain();
            const std::string& text = onStderr ? err_ : out_;
            std::size_t at = from;
            for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) {
                const std::string line = text.substr(at, nl - at);
                if (std::regex_search(line, pattern)) {
                    from = nl + 1;
                    return line;
                }
            }
            if (std::chrono::steady_clock::now() > until || exited()) return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
    void signal(int sig) const { kill(pid_, sig); }
    /// Waits for the exit (at most `seconds`); the exit code, or -1 for a signal or a timeout.
    int wait(double seconds = 30) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!exited() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        drain();
        return exited_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
    }
    const std::string& out() { drain(); return out_; }
    const std::string& err() { drain(); return err_; }

private:
    bool exited() {
        if (!exited_ && waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
        return exited_;
    }
    void drain() {
        char buf[4096];
        for (ssize_t n; (n = read(outFd_, buf, sizeof buf)) > 0;) out_.append(buf, static_cast<std::size_t>(n));
        for (ssize_t n; (n = read(errFd_, buf, sizeof buf)) > 0;) err_.append(buf, static_cast<std::size_t>(n));
    }
    pid_t pid_ = -1;
    int outFd_ = -1, errFd_ = -1;
    int status_ = 0;
    bool exited_ = false;
    std::string out_, err_;
    std::size_t outSeen_ = 0, errSeen_ = 0;
};

/// A private X server (Xvfb picks a free display and says which): tests that open windows in parallel
/// never share one. DISPLAY is set for this process (and so for the children it starts) while it lives.
class Xvfb {
public:
    Xvfb() {
        int fds[2];
        if (pipe(fds) != 0) return;
        const std::string fd = std::to_string(fds[1]);
        std::vector<std::string> argv{"/usr/bin/Xvfb", "-displayfd", fd, "-screen", "0", "1280x720x24", "-nolisten", "tcp"};
        std::vector<char*> args = detail::cArgs(argv);
        if (posix_spawn(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
        close(fds[1]);
        std::string number;
        char c;
        while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
        close(fds[0]);
        if (pid_ > 0 && !number.empty()) {
            display_ = ":" + number;
            setenv("DISPLAY", display_.c_str(), 1);
        }
    }
    ~Xvfb() {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
        }
        unsetenv("DISPLAY");
    }
    bool ok() const { return !display_.empty(); }
    const std::string& display() const { return display_; }

private:
    pid_t pid_ = -1;
    std::string display_;
};

/// Runs xdotool (on this process's DISPLAY) with these arguments, e.g. xdotool("key", "Escape", "q"); its exit code.
template <typename... Args>
int xdotool(const Args&... args) {
    return run({"xdotool", std::string(args)...});
}

/// Waits until a window whose title matches `nameRegex` exists and has the keyboard focus; 0 when it has.
inline int focusWindow(const std::string& nameRegex) {
    RunOptions quiet;
    quiet.stdoutFile = "/dev/null";  // xdotool prints the window id
    return run({"xdotool", "search", "--sync", "--name", nameRegex, "windowfocus", "--sync"}, quiet);
}

/// The bytes of a file, or empty.
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Replaces a file the way vim saves: write a temporary file, rename it over (the inode changes).
inline void saveByRename(const std::filesystem::path& p, const std::string& text) {
    const std::filesystem::path tmp = p.string() + ".swp";
    std::ofstream(tmp, std::ios::binary) << text;
    std::filesystem::rename(tmp, p);
}

/// Rewrites a file the way VS Code saves: truncate, then write in place (same inode).
inline void saveInPlace(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

}  // namespace deixis::testing
