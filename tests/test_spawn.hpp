// Tests run other programs (deixis, xdotool, swipl) from an argument vector with posix_spawn: no shell.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace deixis::testing {

/// How `run` starts a program. What a shell line said with `cd DIR &&`, `< f`, `> f`, `2> f`, `printf .. |`
/// and `VAR=x` is said here; whatever is left unset is inherited from this process.
struct RunOptions {
    std::string workdir;        // runs there (empty: this process's directory); files below are opened after it
    std::string stdinFile;      // stdin read from this file
    bool pipeInput = false;     // stdin is a pipe this process writes `input` to, then closes
    std::string input;
    std::string stdoutFile;     // stdout written to this file (created or truncated; "/dev/null" to drop it)
    std::string stderrFile;     // the same for stderr
    bool captureOut = false;    // keep stdout in RunResult::out (a pipe drained while it runs)
    bool captureErr = false;    // keep stderr in RunResult::err
    std::vector<std::pair<std::string, std::string>> env;  // set (or replaced) in its environment only
};

/// How a program ended.
struct RunResult {
    int code = -1;  // its exit status; 128 + N when killed by signal N; -1 when it could not be started
    std::string out, err;
};

namespace detail {

/// argv as the NULL-terminated array exec wants; the strings stay owned by `argv`.
inline std::vector<char*> cArgs(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    return args;
}

/// This process's environment with `extra` set on top.
inline std::vector<std::string> environment(const std::vector<std::pair<std::string, std::string>>& extra) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        bool replaced = false;
        for (const auto& [name, value] : extra) replaced = replaced || entry.rfind(name + "=", 0) == 0;
        if (!replaced) env.push_back(entry);
    }
    for (const auto& [name, value] : extra) env.push_back(name + "=" + value);
    return env;
}

inline RunResult reap(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    RunResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    return r;
}

}  // namespace detail

/// A started program (looked up on PATH when argv[0] has no '/'). wait() feeds its input, drains what is
/// captured and reaps it; a Process dropped while it still runs is killed, so no test leaves one behind.
class Process {
public:
    Process(const std::vector<std::string>& argv, const RunOptions& options) : input_(options.input) {
        if (argv.empty()) return;
        int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
        // O_CLOEXEC: the child keeps only the ends dup2'ed onto 0, 1 and 2.
        if ((options.pipeInput && pipe2(in, O_CLOEXEC) != 0) || (options.captureOut && pipe2(out, O_CLOEXEC) != 0) ||
            (options.captureErr && pipe2(err, O_CLOEXEC) != 0))
            return;
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        if (!options.workdir.empty()) posix_spawn_file_actions_addchdir_np(&fa, options.workdir.c_str());
        if (options.pipeInput)
            posix_spawn_file_actions_adddup2(&fa, in[0], 0);
        else if (!options.stdinFile.empty())
            posix_spawn_file_actions_addopen(&fa, 0, options.stdinFile.c_str(), O_RDONLY, 0);
        if (options.captureOut)
            posix_spawn_file_actions_adddup2(&fa, out[1], 1);
        else if (!options.stdoutFile.empty())
            posix_spawn_file_actions_addopen(&fa, 1, options.stdoutFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (options.captureErr)
            posix_spawn_file_actions_adddup2(&fa, err[1], 2);
        else if (!options.stderrFile.empty())
            posix_spawn_file_actions_addopen(&fa, 2, options.stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const std::vector<std::string> env = detail::environment(options.env);
        std::vector<char*> envp = detail::cArgs(env);
        std::vector<char*> args = detail::cArgs(argv);
        if (posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), envp.data()) != 0) pid_ = -1;
        posix_spawn_file_actions_destroy(&fa);
        for (int fd : {in[0], out[1], err[1]})
            if (fd >= 0) close(fd);
        inFd_ = in[1];
        outFd_ = out[0];
        errFd_ = err[0];
        if (inFd_ >= 0) fcntl(inFd_, F_SETFL, O_NONBLOCK);
        if (pid_ < 0) closeAll();
    }
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;
    ~Process() {
        closeAll();
        if (pid_ > 0) {
            kill(pid_, SIGKILL);
            detail::reap(pid_);
        }
    }
    bool started() const { return pid_ > 0; }

    /// Runs it to its end: its exit code and what was captured.
    RunResult wait() {
        if (pid_ <= 0) return {};
        std::string out, err;
        std::size_t written = 0;
        if (inFd_ >= 0 && input_.empty()) closeFd(inFd_);
        while (inFd_ >= 0 || outFd_ >= 0 || errFd_ >= 0) {
            std::vector<pollfd> fds;
            for (int fd : {inFd_, outFd_, errFd_})
                if (fd >= 0) fds.push_back({fd, static_cast<short>(fd == inFd_ ? POLLOUT : POLLIN), 0});
            if (poll(fds.data(), fds.size(), -1) < 0) {
                if (errno == EINTR) continue;
                break;
            }
            for (const pollfd& p : fds) {
                if (p.revents == 0) continue;
                if (p.fd == inFd_) {
                    // A program that exits unread would raise SIGPIPE here: ignored just for this write.
                    struct sigaction ignore {}, saved {};
                    ignore.sa_handler = SIG_IGN;
                    sigaction(SIGPIPE, &ignore, &saved);
                    const ssize_t n = write(inFd_, input_.data() + written, input_.size() - written);
                    sigaction(SIGPIPE, &saved, nullptr);
                    if (n > 0) written += static_cast<std::size_t>(n);
                    if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input_.size()) closeFd(inFd_);
                } else {
                    char buf[4096];
                    const ssize_t n = read(p.fd, buf, sizeof buf);
                    if (n > 0)
                        (p.fd == outFd_ ? out : err).append(buf, static_cast<std::size_t>(n));
                    else if (n == 0 || (errno != EINTR && errno != EAGAIN))
                        closeFd(p.fd == outFd_ ? outFd_ : errFd_);
                }
            }
        }
        closeAll();
        RunResult r = detail::reap(pid_);
        pid_ = -1;
        r.out = std::move(out);
        r.err = std::move(err);
        return r;
    }

private:
    static void closeFd(int& fd) {
        if (fd >= 0) close(fd);
        fd = -1;
    }
    void closeAll() {
        closeFd(inFd_);
        closeFd(outFd_);
        closeFd(errFd_);
    }
    pid_t pid_ = -1;
    int inFd_ = -1, outFd_ = -1, errFd_ = -1;
    std::string input_;
};

/// Runs a program to its end; its exit code (-1: it could not be started).
inline int run(const std::vector<std::string>& argv, const RunOptions& options = {}) {
    return Process(argv, options).wait().code;
}

/// Runs a program to its end with stdout and stderr captured.
inline RunResult capture(const std::vector<std::string>& argv, RunOptions options = {}) {
    options.captureOut = options.captureErr = true;
    return Process(argv, options).wait();
}

}  // namespace deixis::testing
