// Hostile files through the command line, as a user meets them: binary bytes, paths leading outside.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "test_spawn.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
    int code = -1;
    std::string out, err;
};

/// A scratch directory of this test process (CTest runs test cases in parallel).
fs::path scratch() {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / ("hostile-" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}

/// deixis with these arguments (and `options`: a piped stdin), its stdout and stderr captured.
Run runDeixis(const std::vector<std::string>& args, const deixis::testing::RunOptions& options = {}) {
    std::vector<std::string> argv{DEIXIS_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    const deixis::testing::RunResult r = deixis::testing::capture(argv, options);
    return {r.code, r.out, r.err};
}

/// Options that pipe `text` into the program's stdin, as `printf TEXT | deixis ...` does.
deixis::testing::RunOptions piping(const std::string& text) {
    deixis::testing::RunOptions o;
    o.pipeInput = true;
    o.input = text;
    return o;
}

/// Every byte a terminal shows as itself: printable ASCII, line breaks between messages, UTF-8 above.
bool cleanLines(const std::string& s) {
    for (unsigned char c : s)
        if ((c < 0x20 && c != '\n') || c == 0x7F) return false;
    return true;
}

/// Bytes of a binary file: every control byte, a terminal escape sequence, invalid UTF-8.
std::string binaryBytes() {
    std::string b;
    for (int i = 0; i < 256; ++i) b += static_cast<char>(i);
    return "\x1b]0;owned\x07\x1b[2J" + b + "\xff\xfe\xc0\xaf\n= \x01\n";
}

}  // namespace

TEST_CASE("cli: checking a binary file prints clean lines, never its raw bytes", "[cli][text]") {
    const fs::path dir = scratch();
    write(dir / "binary.lvl", binaryBytes());
    write(dir / "binary.pl", binaryBytes());
    const Run level = runDeixis({"level", "check", (dir / "binary.lvl").string()});
    CHECK(level.code == 1);
    CHECK_FALSE(level.err.empty());
    CHECK(cleanLines(level.err));
    const Run brain = runDeixis({"brain", "check", (dir / "binary.pl").string()});
    CHECK(brain.code == 1);
    CHECK_FALSE(brain.err.empty());
    CHECK(cleanLines(brain.err));
    CHECK_THAT(brain.err, Catch::Contains("\\x1b"));
    fs::remove_all(scratch());
}

TEST_CASE("cli: a level whose brain path leads outside is refused at the value, unread", "[cli][paths]") {
    const fs::path dir = scratch() / "shared";
    const std::string map = "map:\n#####\n#@.X#\n#####\n";
    write(dir / "escape.lvl", "name = x\nbrain.ghost = ../../../../../../../../../../etc/passwd\n" + map);
    const Run escape = runDeixis({"record", (dir / "escape.lvl").string(), "--autopilot", "--ticks", "1", "--out",
                               (dir / "x.replay").string()});
    CHECK(escape.code != 0);
    CHECK_THAT(escape.err, Catch::Contains("escape.lvl:2:15: error: brain.ghost: '../../../../../../../../../../etc/passwd' "
                                           "leads to '/etc/passwd', outside this file's directory"));
    CHECK_THAT(escape.err, !Catch::Contains("root:"));  // nothing of the file is read, let alone echoed
    CHECK_FALSE(fs::exists(dir / "x.replay"));

    fs::create_symlink("/etc/passwd", dir / "innocent.pl");
    write(dir / "link.lvl", "name = x\n\nbrain.thief =   innocent.pl\n" + map);
    const Run link = runDeixis({"record", (dir / "link.lvl").string(), "--autopilot", "--ticks", "1", "--out",
                             (dir / "y.replay").string()});
    CHECK(link.code != 0);
    CHECK_THAT(link.err, Catch::Contains("link.lvl:3:17: error: brain.thief: 'innocent.pl' leads to '/etc/passwd' "
                                         "through a symbolic link, outside"));
    CHECK_FALSE(fs::exists(dir / "y.replay"));

    // Its neighbours it may name: a brain shipped next to the level.
    fs::copy_file(fs::path(DEIXIS_SOURCE_DIR) / "assets/brains/ghost.pl", dir / "my_ghost.pl",
                  fs::copy_options::overwrite_existing);
    write(dir / "ok.lvl", "name = x\nbrain.ghost = my_ghost.pl\n" + map);
    const Run ok = runDeixis({"record", (dir / "ok.lvl").string(), "--autopilot", "--ticks", "1", "--out", (dir / "z.replay").string()});
    CHECK(ok.code == 0);
    CHECK(fs::exists(dir / "z.replay"));
    fs::remove_all(scratch());
}

TEST_CASE("cli: a FIFO or a device given as a level is refused at once, not waited on or read forever", "[cli][files]") {
    const fs::path dir = scratch();
    const fs::path fifo = dir / "fifo.tmx";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    fs::create_symlink("/dev/zero", dir / "zero.tmj");
    for (const fs::path& level : {fifo, dir / "zero.tmj"}) {
        const Run check = runDeixis({"level", "check", level.string()});
        CHECK(check.code == 2);
        CHECK(check.err == level.string() + ": error: cannot read file: not a regular file (a device, FIFO or socket)\n");
        const Run record = runDeixis({"record", level.string(), "--autopilot", "--ticks", "1", "--out", (dir / "x.replay").string()});
        CHECK(record.code == 2);
        CHECK_THAT(record.err, Catch::Contains("not a regular file (a device, FIFO or socket)"));
    }
    CHECK_FALSE(fs::exists(dir / "x.replay"));
    fs::remove_all(scratch());
}

TEST_CASE("cli: converting a level whose name is not UTF-8 to a Tiled map is refused by name, not aborted", "[cli][tiled]") {
    const fs::path dir = scratch();
    write(dir / "latin1.lvl", "name = caf\xe9\nmap:\n####\n#@X#\n####\n");
    for (const char* ext : {".tmj", ".tmx"}) {
        const fs::path out = dir / (std::string("latin1") + ext);
        const Run r = runDeixis({"level", "convert", (dir / "latin1.lvl").string(), out.string()});
        CHECK(r.code == 1);
        CHECK(r.err == out.string() + ": error: a Tiled map cannot say this: name 'caf\\xe9' is not UTF-8 text (a Tiled map is UTF-8)\n");
        CHECK_FALSE(fs::exists(out));
    }
    fs::remove_all(scratch());
}

TEST_CASE("cli: an --input script may be standard input, /dev/null or a pipe, a directory or an endless device is refused", "[cli][files]") {
    const fs::path dir = scratch();
    const std::string level = std::string(DEIXIS_SOURCE_DIR) + "/levels/tutorial.lvl";
    // `-` is standard input, piped in: the hero walks east for 30 ticks, and the run is the script's length.
    const Run piped = runDeixis({"play", level, "--headless", "--input", "-"}, piping("30 E\n"));
    CHECK(piped.code == 0);
    CHECK_THAT(piped.out, Catch::Contains("(headless, scripted input): 30 ticks"));
    // /dev/null: an empty script, the hero stands still.
    const Run empty = runDeixis({"play", level, "--headless", "--input", "/dev/null", "--ticks", "5"});
    CHECK(empty.code == 0);
    CHECK_THAT(empty.out, Catch::Contains("(headless, scripted input): 5 ticks"));
    // A FIFO with a writer on the other side: read to its end.
    const fs::path fifo = dir / "moves.fifo";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    std::thread writer([&fifo] {
        // Its own SIGPIPE, should deixis close the FIFO early, stays with this thread (and dies with it).
        sigset_t pipeSignal;
        sigemptyset(&pipeSignal);
        sigaddset(&pipeSignal, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipeSignal, nullptr);
        std::ofstream(fifo, std::ios::binary) << "20 N fire\n";  // opening waits for deixis to open it to read
    });
    const Run fromFifo = runDeixis({"record", level, "--input", fifo.string(), "--ticks", "20", "--out", (dir / "f.replay").string()});
    // Had deixis never opened the FIFO, this opens it for the writer (the checks fail; the test does not hang).
    const int unblock = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    writer.join();
    if (unblock >= 0) close(unblock);
    CHECK(fromFifo.code == 0);
    CHECK(fs::exists(dir / "f.replay"));
    // Bad scripts through a pipe say where, as from a file, under the name <stdin>.
    const Run bad = runDeixis({"play", level, "--headless", "--input", "-"}, piping("10 NNE\n"));
    CHECK(bad.code == 1);
    CHECK_THAT(bad.err, Catch::Contains("<stdin>:1:4: error: unknown direction 'NNE'"));
    // A directory is no script; an endless device stops at the size cap.
    const Run directory = runDeixis({"play", level, "--headless", "--input", dir.string()});
    CHECK(directory.code == 2);
    CHECK_THAT(directory.err, Catch::Contains(": error: cannot read input script: is a directory"));
    const Run zero = runDeixis({"play", level, "--headless", "--input", "/dev/zero"});
    CHECK(zero.code == 2);
    CHECK_THAT(zero.err, Catch::Contains("/dev/zero: error: cannot read input script: larger than 64 MiB"));
    // The levels, brains and tilesets that other files name stay regular files only (readFile).
    fs::remove_all(scratch());
}
