// Whole-file reading and writing, and finding files that other files name.
#include "files/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

namespace deixis::game {

namespace fs = std::filesystem;

std::optional<std::string> readFile(const std::string& path, std::string* error) {
    auto fail = [&](const char* why) -> std::optional<std::string> {
        if (error) *error = why;
        return std::nullopt;
    };
    std::error_code ec;
    if (fs::is_directory(path, ec)) return fail("is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(errno == ENOENT ? "no such file" : errno == EACCES ? "permission denied" : "cannot open");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return fail("read error");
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

std::string locate(const std::string& path, const std::string& near) {
    std::error_code ec;
    if (path.empty() || fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
    // The binary lives in <source>/build*/deixis: its parent's parent is the source tree.
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path candidate = exe.parent_path().parent_path() / path;
        if (fs::exists(candidate, ec)) return candidate.string();
    }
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
