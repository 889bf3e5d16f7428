// Fanning a tune step out over GNU parallel: the sweep's shards, their runs.jsonl read back and counted.
#include "tune_fanout.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "files/files.hpp"
#include "files/process.hpp"

namespace deixis::app {

namespace fs = std::filesystem;

namespace {

/// This program, as the hosts run it (the same path on each).
std::string selfPath() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("deixis") : p.string();
}

std::vector<std::string> parallelArgs(const FanOut& fan, const FanOutStep& s, const fs::path& work) {
    std::vector<std::string> a{"parallel", "--will-cite", "--quote", "--halt", "now,fail=1", "--jobs", std::to_string(fan.jobsPerHost)};
    for (const std::string& login : fan.sshlogins) a.insert(a.end(), {"--sshlogin", login});
    const std::string shard = (work / "shard{}").string();
    // Remote hosts: the level goes along, each shard's folder comes back, and both are removed there.
    a.insert(a.end(), {"--workdir", ".", "--basefile", s.level, "--return", shard, "--cleanup"});
    a.insert(a.end(), {selfPath(), "sweep", s.level, "--runs", std::to_string(s.runs), "--seed", std::to_string(s.seed),
                       "--players", std::to_string(s.players), "--jobs", "1", "--set", s.key + "=" + s.value,
                       "--shard", "{}/" + std::to_string(fan.shards), "--out", shard});
    if (s.ticks) a.insert(a.end(), {"--ticks", std::to_string(s.ticks)});
    a.push_back(":::");
    for (int i = 0; i < fan.shards; ++i) a.push_back(std::to_string(i));
    return a;
}

}  // namespace

std::optional<int> playShards(const FanOut& fan, const FanOutStep& s) {
    const fs::path work = fs::path(fan.workDir) / "fanout" / ("step" + std::to_string(s.index));
    std::error_code ec;
    fs::remove_all(work, ec);  // a step interrupted before: its shards are played again
    fs::create_directories(work, ec);
    const game::ProgramResult r = game::runProgram(parallelArgs(fan, s, work));
    if (!r.ok()) {
        const std::string why = !r.started ? r.failure + " (GNU parallel: apt-get install parallel)"
                                           : "exit " + std::to_string(r.exitCode) + ": " + r.errors;
        std::fprintf(stderr, "deixis tune: the fan-out of step %d failed: %s\n", s.index, why.c_str());
        return std::nullopt;
    }
    int wins = 0, runs = 0;
    for (int i = 0; i < fan.shards; ++i) {
        const fs::path lines = work / ("shard" + std::to_string(i)) / "runs.jsonl";
        const std::optional<std::string> text = game::readFile(lines.string());
        if (!text) {
            std::fprintf(stderr, "deixis tune: step %d: shard %d left no %s\n", s.index, i, lines.string().c_str());
            return std::nullopt;
        }
        std::istringstream in(*text);
        for (std::string line; std::getline(in, line);) {
            if (line.empty()) continue;
            const nlohmann::ordered_json j = nlohmann::ordered_json::parse(line, nullptr, false);
            if (j.is_discarded()) {
                std::fprintf(stderr, "deixis tune: step %d: %s: unreadable run line\n", s.index, lines.string().c_str());
                return std::nullopt;
            }
            ++runs;
            wins += j.value("outcome", std::string()) == "completed";
        }
    }
    if (runs != s.runs) {
        std::fprintf(stderr, "deixis tune: step %d: the shards hold %d runs, %d were asked for\n", s.index, runs, s.runs);
        return std::nullopt;
    }
    fs::remove_all(work, ec);  // counted: the step's numbers go to steps.jsonl like any other step's
    fs::remove(work.parent_path(), ec);  // DIR/fanout too, once empty
    return wins;
}

}  // namespace deixis::app
