// Entry point of the `deixis` binary: `deixis <command> [args]`, commands registered by cmd_*.cpp.
#include "command.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "files/dirs.hpp"

namespace deixis {
extern const char* const kVersion;    // generated/build_commit.cpp (cmake/BuildId.cmake)
extern const char* const kGitCommit;  // 12 hex digits, "-dirty" with uncommitted changes, or "unknown"
}  // namespace deixis

namespace deixis::app {

static std::vector<Command>& registry() {
    static std::vector<Command> all;  // function-local: safe from static-initialization order
    return all;
}

void registerCommand(const Command& command) {
    auto& all = registry();
    all.push_back(command);
    std::sort(all.begin(), all.end(),
              [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
}

const std::vector<Command>& commands() { return registry(); }

static void printUsage(std::FILE* out) {
    std::fprintf(out,
                 "%s: an arcade game whose monsters think with role passing\n\n"
                 "usage: deixis <command> [options]      (deixis <command> --help for its options)\n\n"
                 "commands:\n",
                 DEIXIS_BUILD_ID);
    for (const Command& c : commands()) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
    if (game::runningFromSourceTree())  // an installed game has no launcher
        std::fprintf(out, "  %-8s %s\n  %-8s %s\n", "test", "build and run the test suite (launcher only: ./deixis test)",
                     "bench", "kernel and frame benchmarks (launcher only: ./deixis bench ...)");
    std::fprintf(out, "\nexit codes: 0 success, 1 a check failed (invalid file, desync), 2 bad usage or unreadable input\n");
}

}  // namespace deixis::app

int main(int argc, char** argv) {
    using namespace deixis::app;
    if (argc < 2) {
        printUsage(stderr);
        return kExitUsage;
    }
    const char* name = argv[1];
    if (!std::strcmp(name, "--help") || !std::strcmp(name, "-h") || !std::strcmp(name, "help")) {
        printUsage(stdout);
        return kExitOk;
    }
    if (!std::strcmp(name, "--version")) {
        // The commit is beside the build id, not in it: replays record the build id (cmake/BuildId.cmake).
        std::printf("deixis %s (commit %s)\nbuild id: %s\n", deixis::kVersion, deixis::kGitCommit, DEIXIS_BUILD_ID);
        return kExitOk;
    }
    for (const Command& c : commands())
        if (!std::strcmp(c.name, name)) return c.run(argc - 1, argv + 1);
    std::fprintf(stderr, "deixis: unknown command '%s' (try deixis --help)\n", name);
    return kExitUsage;
}
