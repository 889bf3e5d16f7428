// runProgram: arguments reach the program as given (no shell), streams are piped, failures are values.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "files/process.hpp"

namespace deixis::game {

TEST_CASE("runProgram passes shell metacharacters through as plain arguments", "[files][process]") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "deixis_process_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string marker = (dir / "PWNED").string();
    // Were this given to a shell, each of these would create `marker` or split the argument.
    const std::string nasty = "$(touch " + marker + ") `touch " + marker + "`; touch " + marker + " 'x\" \n é";
    ProgramOptions o;
    o.captureOutput = true;
    const ProgramResult r = runProgram({"printf", "%s", nasty}, o);
    CHECK(r.ok());
    CHECK(r.output == nasty);
    CHECK_FALSE(std::filesystem::exists(marker));
    std::filesystem::remove_all(dir);
}

TEST_CASE("runProgram feeds stdin and keeps stdout and stderr apart", "[files][process]") {
    std::string big(300000, 'x');  // more than a pipe holds: both directions must be drained
    ProgramOptions o;
    o.input = big;
    o.captureOutput = true;
    const ProgramResult r = runProgram({"cat"}, o);
    CHECK(r.ok());
    CHECK(r.output.size() == big.size());
    const ProgramResult e = runProgram({"sh", "-c", "echo oops >&2; exit 3"});
    CHECK(e.started);
    CHECK(e.exitCode == 3);
    CHECK(e.errors == "oops\n");
}

TEST_CASE("runProgram reports a program that is not there instead of failing later", "[files][process]") {
    const ProgramResult r = runProgram({"deixis-no-such-program-here"});
    CHECK_FALSE(r.ok());
    CHECK_FALSE(r.started);
    CHECK(r.failure.find("deixis-no-such-program-here") != std::string::npos);
    CHECK_FALSE(runProgram({}).started);
}

}  // namespace deixis::game
