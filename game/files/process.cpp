// runProgram: posix_spawnp with an argument vector, the child's three streams drained through poll.
#include "files/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace deixis::game {

namespace {

constexpr std::size_t kMaxErrors = 64 * 1024;

/// A pipe whose ends close themselves; both ends are O_CLOEXEC so no other child inherits them.
struct Pipe {
    int fd[2] = {-1, -1};
    bool open() { return ::pipe2(fd, O_CLOEXEC) == 0; }
    static void close(int& f) {
        if (f >= 0) ::close(f);
        f = -1;
    }
    ~Pipe() {
        close(fd[0]);
        close(fd[1]);
    }
};

ProgramResult notStarted(const std::string& why) {
    ProgramResult r;
    r.failure = why;
    return r;
}

}  // namespace

ProgramResult runProgram(const std::vector<std::string>& argv, const ProgramOptions& options) {
    if (argv.empty() || argv[0].empty()) return notStarted("no program named");
    Pipe in, out, err;
    if (!in.open() || !out.open() || !err.open()) return notStarted(std::string("pipe: ") + std::strerror(errno));

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in.fd[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out.fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, err.fd[1], STDERR_FILENO);
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return notStarted(argv[0] + ": " + std::strerror(rc));
    Pipe::close(in.fd[0]);
    Pipe::close(out.fd[1]);
    Pipe::close(err.fd[1]);

    ProgramResult result;
    result.started = true;
    // A child that exits without reading its stdin must not kill this process with SIGPIPE.
    struct sigaction ignore {}, previous {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &previous);
    std::size_t written = 0;
    if (options.input.empty()) Pipe::close(in.fd[1]);
    char buffer[65536];
    while (out.fd[0] >= 0 || err.fd[0] >= 0 || in.fd[1] >= 0) {
        pollfd fds[3];
        int n = 0;
        if (in.fd[1] >= 0) fds[n++] = {in.fd[1], POLLOUT, 0};
        if (out.fd[0] >= 0) fds[n++] = {out.fd[0], POLLIN, 0};
        if (err.fd[0] >= 0) fds[n++] = {err.fd[0], POLLIN, 0};
        if (::poll(fds, static_cast<nfds_t>(n), -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (int k = 0; k < n; ++k) {
            if (fds[k].revents == 0) continue;
            if (fds[k].fd == in.fd[1]) {
                const std::string_view rest = options.input.substr(written);
                const ssize_t w = ::write(in.fd[1], rest.data(), std::min<std::size_t>(rest.size(), sizeof buffer));
                if (w > 0) written += static_cast<std::size_t>(w);
                if (w < 0 && errno != EINTR && errno != EAGAIN) written = options.input.size();  // it stopped reading
                if (written >= options.input.size()) Pipe::close(in.fd[1]);
                continue;
            }
            const bool isOut = fds[k].fd == out.fd[0];
            const ssize_t r = ::read(fds[k].fd, buffer, sizeof buffer);
            if (r > 0) {
                if (isOut && options.captureOutput) result.output.append(buffer, static_cast<std::size_t>(r));
                if (!isOut) {
                    result.errors.append(buffer, static_cast<std::size_t>(r));
                    if (result.errors.size() > kMaxErrors) result.errors.erase(0, result.errors.size() - kMaxErrors);
                }
            } else if (r == 0 || (errno != EINTR && errno != EAGAIN)) {
                Pipe::close(isOut ? out.fd[0] : err.fd[0]);
            }
        }
    }
    ::sigaction(SIGPIPE, &previous, nullptr);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) {
        result.exitCode = WEXITSTATUS(status);
        // posix_spawnp reports a program it could not exec as exit status 127 (glibc).
        if (result.exitCode == 127 && result.errors.empty()) result.failure = argv[0] + ": cannot be run (not installed?)";
    } else if (WIFSIGNALED(status)) {
        result.exitCode = 128 + WTERMSIG(status);
        result.failure = "killed by signal " + std::to_string(WTERMSIG(status));
    }
    return result;
}

}  // namespace deixis::game
