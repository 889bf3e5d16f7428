// Whole-file reading and writing, and finding files that other files name.
#include "files/files.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "files/dirs.hpp"

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

/// Reads `fd` to its end (and closes it), at most `maxBytes` (else "larger than ..."); `reserve` is the
/// size expected. A descriptor someone else made non-blocking (a shared pipe on stdin) is waited on.
std::optional<std::string> readToEnd(int fd, std::size_t maxBytes, std::size_t reserve, const std::string& tooLarge,
                                     std::string* error) {
    std::string bytes;
    bytes.reserve(std::min(reserve, maxBytes));
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            bytes.append(buffer, static_cast<std::size_t>(n));
            if (bytes.size() > maxBytes) {
                ::close(fd);
                if (error) *error = tooLarge;
                return std::nullopt;
            }
        } else if (n == 0) {
            break;
        } else if (errno == EAGAIN) {
            pollfd p{fd, POLLIN, 0};
            ::poll(&p, 1, -1);
        } else if (errno != EINTR) {
            ::close(fd);
            if (error) *error = "read error";
            return std::nullopt;
        }
    }
    ::close(fd);
    return bytes;
}

const char* openError() {
    return errno == ENOENT || errno == ENOTDIR ? "no such file" : errno == EACCES ? "permission denied" : "cannot open";
}

}  // namespace

std::optional<std::string> readFile(const std::string& path, std::string* error) {
    auto fail = [&](const char* why) -> std::optional<std::string> {
        if (error) *error = why;
        return std::nullopt;
    };
    // Opened without blocking and judged by what was opened (not by the name, which could change in
    // between): only a regular file is read. A FIFO would block the open until a writer came, and a
    // device such as /dev/zero never ends; a level or brain named by another file could be either.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return fail(openError());
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const bool directory = S_ISDIR(st.st_mode);
        ::close(fd);
        return fail(directory ? "is a directory" : "not a regular file (a device, FIFO or socket)");
    }
    // Every file the product reads is far below this; /proc/kcore, a regular file to stat, claims 128 TB.
    constexpr std::size_t kMaxBytes = std::size_t{1} << 30;
    if (static_cast<std::uint64_t>(st.st_size) > kMaxBytes) {
        ::close(fd);
        return fail("larger than 1 GiB");
    }
    return readToEnd(fd, kMaxBytes, static_cast<std::size_t>(std::max<off_t>(st.st_size, 0)), "larger than 1 GiB", error);
}

std::optional<std::string> readUserStream(const std::string& path, std::size_t maxBytes, std::string* error) {
    auto fail = [&](const char* why) -> std::optional<std::string> {
        if (error) *error = why;
        return std::nullopt;
    };
    // Standard input is duplicated so that closing what was read leaves fd 0 to the process.
    const int fd = path == "-" ? ::fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3) : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return fail(path == "-" ? "standard input is closed" : openError());
    struct stat st {};
    if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode) || S_ISSOCK(st.st_mode)) {
        const bool directory = S_ISDIR(st.st_mode);
        ::close(fd);
        return fail(directory ? "is a directory" : "a socket, not a file or a pipe");
    }
    const std::string tooLarge = "larger than " + mebibytes(maxBytes);
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > maxBytes) {
        ::close(fd);
        return fail(tooLarge.c_str());
    }
    return readToEnd(fd, maxBytes, S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0, tooLarge, error);
}

bool writeFile(const std::string& path, std::string_view bytes, std::string* error) {
    // A temporary of this process and call alone (two games saving high scores at once must not write
    // into one temporary), flushed to the disk before the rename, so a crash leaves the old file or
    // the new one, never a mix.
    static std::atomic<unsigned> calls{0};
    std::error_code ec;
    const fs::path target(path);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const std::string temp = target.string() + ".part." + std::to_string(::getpid()) + "." + std::to_string(calls++);
    const auto fail = [&](const char* what) {
        if (error) *error = path + ": error: cannot write the file (" + what + ": " + std::strerror(errno) + ")";
        ::unlink(temp.c_str());
        return false;
    };
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        if (error) *error = path + ": error: cannot write the file (" + std::strerror(errno) + ")";
        return false;
    }
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            return fail("write");
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file system that cannot sync (tmpfs on some kernels)
        ::close(fd);
        return fail("fsync");
    }
    if (::close(fd) != 0) return fail("close");
    if (::rename(temp.c_str(), path.c_str()) != 0) return fail("rename");
    return true;
}

bool LineFile::open(const std::string& path, std::string* error) {
    if (file_) std::fclose(file_);
    std::error_code ec;
    const fs::path target(path);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    file_ = std::fopen(path.c_str(), "w");
    if (!file_ && error) *error = path + ": error: cannot write the file (" + std::strerror(errno) + ")";
    return file_ != nullptr;
}

void LineFile::writeLine(std::string_view line) {
    if (!file_) return;
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fputc('\n', file_);
}

LineFile::~LineFile() {
    if (file_) std::fclose(file_);
}

std::string locate(const std::string& path, const std::string& near) {
    std::error_code ec;
    if (path.empty() || fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
    if (const fs::path candidate = fs::path(dataDir()) / path; fs::exists(candidate, ec)) return candidate.string();
    if (!near.empty()) {
        fs::path dir = fs::absolute(near, ec).parent_path();
        for (int depth = 0; depth < 8 && !dir.empty(); ++depth) {
            const fs::path candidate = dir / path;
            if (fs::exists(candidate, ec)) return candidate.string();
            if (dir == dir.parent_path()) break;
            dir = dir.parent_path();
        }
    }
    return path;
}

}  // namespace deixis::game
