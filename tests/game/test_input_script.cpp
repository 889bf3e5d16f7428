// Input scripts (`--input`): runs, positioned errors, the text as Windows editors save it, and the streams they come from.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "files/files.hpp"
#include "input/input_script.hpp"

using namespace deixis::game;

TEST_CASE("an input script reads runs, merging equal neighbours", "[input][script]") {
    const InputScript s = parseInputScript("# walk\n60 E\n30 e\n2 NE fire\n- # stand\n", "s.input");
    REQUIRE(s.errors.empty());
    REQUIRE(s.runs.size() == 3);
    CHECK(s.runs[0].count == 90);
    CHECK(s.runs[1].input.buttons == TickInput::kFire);
    CHECK(s.runs[2].count == 1);
    CHECK(s.ticks() == 93);
}

TEST_CASE("an input script saved with a BOM and CRLF reads the same, errors at the same columns", "[input][script][text]") {
    const InputScript a = parseInputScript("60 E\n30 NE fire\n", "s.input");
    const InputScript b = parseInputScript("\xEF\xBB\xBF" "60 E\r\n30 NE fire\r\n", "s.input");
    REQUIRE(b.errors.empty());
    CHECK(a.runs == b.runs);
    const InputScript bad = parseInputScript("\xEF\xBB\xBF" "NNE\r\n60\r\n", "s.input");
    REQUIRE(bad.errors.size() == 2);
    CHECK(bad.errors[0].line == 1);
    CHECK(bad.errors[0].col == 1);
    CHECK(bad.errors[0].message == "unknown direction 'NNE', expected one of - E NE N NW W SW S SE");
    CHECK(bad.errors[1].line == 2);
    CHECK(bad.errors[1].col == 3);  // just after "60", not after the '\r'
    CHECK(bad.runs.empty());
}

TEST_CASE("equal lines merge only up to what one run holds", "[input][script]") {
    std::string text;
    for (int i = 0; i < 430; ++i) text += "10000000 E\n";  // 4.3e9 ticks: more than a u32 run
    const InputScript s = parseInputScript(text, "long.input");
    REQUIRE(s.errors.empty());
    REQUIRE(s.runs.size() == 2);
    CHECK(s.ticks() == 4'300'000'000ull);
    CHECK(s.runs[0].count == 4'290'000'000u);
}

TEST_CASE("readUserStream reads what a user names: files, /dev/null, FIFOs, a cap ends endless ones", "[input][files]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / ("stream-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "moves.txt") << "60 E\n";
    std::string why;
    CHECK(readUserStream((dir / "moves.txt").string(), 1 << 20, &why) == std::optional<std::string>("60 E\n"));
    CHECK(readUserStream("/dev/null", 1 << 20, &why) == std::optional<std::string>(""));
    const fs::path fifo = dir / "moves.fifo";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    std::thread writer([&] { std::ofstream(fifo) << "30 N fire\n"; });
    CHECK(readUserStream(fifo.string(), 1 << 20, &why) == std::optional<std::string>("30 N fire\n"));
    writer.join();
    CHECK_FALSE(readUserStream("/dev/zero", 1 << 20, &why));
    CHECK(why == "larger than 1 MiB");
    CHECK_FALSE(readUserStream(dir.string(), 1 << 20, &why));
    CHECK(why == "is a directory");
    CHECK_FALSE(readUserStream((dir / "gone.txt").string(), 1 << 20, &why));
    CHECK(why == "no such file");
    // What other files name stays regular files only.
    CHECK_FALSE(readFile("/dev/null", &why));
    fs::remove_all(dir);
}
