// Whole-file reading and writing, and finding files that other files name.
#include "files/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "files/dirs.hpp"

namespace deixis::game {

namespace fs = std::filesystem;

std::optional<std::string> readFile(const std::string& path, std::string* error) {
    auto fail = [&](const char* why) -> std::optional<std::string> {
        if (error) *error = why;
        return std::nullopt;
    };
    // Opened without blocking and judged by what was opened (not by the name, which could change in
    // between): only a regular file is read. A FIFO would block the open until a writer came, and a
    // device such as /dev/zero never ends; a level or brain named by another file could be either.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return fail(errno == ENOENT || errno == ENOTDIR ? "no such file" : errno == EACCES ? "permission denied" : "cannot open");
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const bool directory = S_ISDIR(st.st_mode);
        ::close(fd);
        return fail(directory ? "is a directory" : "not a regular file (a device, FIFO or socket)");
    }
    // Every file the product reads is far below this; /proc/kcore, a regular file to stat, claims 128 TB.
    constexpr off_t kMaxBytes = off_t{1} << 30;
    if (st.st_size > kMaxBytes) {
        ::close(fd);
        return fail("larger than 1 GiB");
    }
    std::string bytes;
    bytes.reserve(static_cast<std::size_t>(std::max<off_t>(st.st_size, 0)));
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            bytes.append(buffer, static_cast<std::size_t>(n));
            if (bytes.size() > static_cast<std::size_t>(kMaxBytes)) {
                ::close(fd);
                return fail("larger than 1 GiB");
            }
        } else if (n == 0) {
            break;
        } else if (errno != EINTR) {
            ::close(fd);
            return fail("read error");
        }
    }
    ::close(fd);
    return bytes;
}

bool writeFile(const std::string& path, std::string_view bytes, std::string* error) {
    std::error_code ec;
    const fs::path target(path);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const fs::path temp = target.string() + ".part";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (out) out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (out) out.flush();
        if (!out) {
            fs::remove(temp, ec);
            if (error) *error = path + ": error: cannot write the file";
            return false;
        }
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        if (error) *error = path + ": error: cannot write the file";
        return false;
    }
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
