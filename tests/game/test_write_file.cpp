// writeFile: whole files or nothing, also with several writers at once (threads and processes).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "files/files.hpp"

namespace fs = std::filesystem;
using deixis::game::readFile;
using deixis::game::writeFile;

namespace {

fs::path scratch(const char* name) {
    const fs::path d = fs::temp_directory_path() / ("deixis-write-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// A file's content written by writer `w`: long enough that two interleaved writes would show.
std::string contentOf(int w) { return std::string(200000, static_cast<char>('a' + w)) + "\n"; }

bool wholeVersion(const std::string& text, int writers) {
    for (int w = 0; w < writers; ++w)
        if (text == contentOf(w)) return true;
    return false;
}

std::size_t leftovers(const fs::path& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename() != "table.json";
    return n;
}

}  // namespace

TEST_CASE("writeFile: writers on four threads at once leave one whole version and no temporaries", "[files][write]") {
    const fs::path dir = scratch("threads");
    const std::string path = (dir / "table.json").string();
    // Catch2's assertions are not thread-safe: the threads count their failures, the test checks after.
    std::atomic<int> failed{0};
    std::vector<std::thread> threads;
    for (int w = 0; w < 4; ++w)
        threads.emplace_back([&, w] {
            for (int i = 0; i < 20; ++i)
                if (!writeFile(path, contentOf(w))) ++failed;
        });
    for (std::thread& t : threads) t.join();
    CHECK(failed == 0);
    const auto text = readFile(path);
    REQUIRE(text);
    CHECK(wholeVersion(*text, 4));
    CHECK(leftovers(dir) == 0);
    fs::remove_all(dir);
}

TEST_CASE("writeFile: two processes saving the same file at once never leave a mix", "[files][write]") {
    const fs::path dir = scratch("procs");
    const std::string path = (dir / "table.json").string();
    std::vector<pid_t> children;
    for (int w = 0; w < 2; ++w) {
        const pid_t pid = ::fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            bool ok = true;
            for (int i = 0; i < 30; ++i) ok = writeFile(path, contentOf(w)) && ok;
            ::_exit(ok ? 0 : 1);
        }
        children.push_back(pid);
    }
    // Meanwhile every read sees a whole version (or, before the first rename, nothing).
    int reads = 0;
    for (int i = 0; i < 200; ++i) {
        const auto text = readFile(path);
        if (!text) continue;
        ++reads;
        INFO("read " << i << ": " << text->size() << " bytes");
        REQUIRE(wholeVersion(*text, 2));
    }
    for (const pid_t pid : children) {
        int status = 0;
        REQUIRE(::waitpid(pid, &status, 0) == pid);
        CHECK(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 0);
    }
    const auto text = readFile(path);
    REQUIRE(text);
    CHECK(wholeVersion(*text, 2));
    CHECK(leftovers(dir) == 0);
    fs::remove_all(dir);
}

TEST_CASE("writeFile: a target in a missing, read-only place fails with a reason and writes nothing", "[files][write]") {
    const fs::path dir = scratch("readonly");
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    std::string error;
    const bool ok = writeFile((dir / "ro" / "table.json").string(), "{}", &error);
    if (::geteuid() != 0) {  // root writes anywhere: the permission half only means something for a user
        CHECK_FALSE(ok);
        CHECK(error.find("cannot write the file") != std::string::npos);
        CHECK(fs::is_empty(dir / "ro"));
    }
    fs::permissions(dir / "ro", fs::perms::owner_all);
    // A directory where the file should be: refused, and the directory is left alone.
    fs::create_directories(dir / "table.json");
    CHECK_FALSE(writeFile((dir / "table.json").string(), "{}", &error));
    CHECK(fs::is_directory(dir / "table.json"));
    fs::remove_all(dir);
}
