// `deixis tune`: finds the value of one level key that gives the win rate a designer asks for.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "core/hash.hpp"
#include "core/hex.hpp"
#include "files/files.hpp"
#include "level/level_edit.hpp"
#include "level/level_file.hpp"
#include "level/level_schema.hpp"
#include "run_load.hpp"
#include "tune_fanout.hpp"
#include "sim/run_files.hpp"
#include "sweep/sweep_run.hpp"
#include "sweep/sweep_summary.hpp"
#include "sweep/tune_plot.hpp"
#include "sweep/tune_search.hpp"

namespace deixis::app {
namespace {

namespace fs = std::filesystem;

constexpr int kVerifyRunsMin = 256;
constexpr int kStepSeedBase = 1'000'000;    // step i's sweep seed: runSeed(S, kStepSeedBase + i)
constexpr int kVerifySeedIndex = 2'000'000;  // the verification's: never a step's

/// Everything that defines one tune, as DIR/tune.json keeps it for --resume.
struct TunePlan {
    std::string level, param, out;
    TuneSpec spec;
    std::uint64_t seed = 1;
    std::uint32_t ticks = 0;
    int verifyRuns = kVerifyRunsMin;
    int players = 1;  // heroes per run, all on the autopilot: a co-op win rate
    std::string levelHash;
};

nlohmann::ordered_json planJson(const TunePlan& p) {
    nlohmann::ordered_json j;
    j["level"] = p.level;
    j["param"] = p.param;
    j["range"] = {p.spec.lo, p.spec.hi};
    j["target"] = p.spec.target;
    j["tolerance"] = p.spec.tolerance;
    j["runs_per_step"] = p.spec.runsPerStep;
    j["max_runs"] = p.spec.maxRuns;
    j["seed"] = p.seed;
    j["ticks"] = p.ticks;
    j["verify_runs"] = p.verifyRuns;
    j["players"] = p.players;
    j["level_hash"] = p.levelHash;
    return j;
}

/// The value as the level file writes it: a whole number for an Int key, else the shortest float text.
std::string valueText(const std::string& key, double v) {
    if (game::headerKeyType(key) == game::HeaderKeyType::Int) return std::to_string(std::llround(v));
    return game::floatText(static_cast<float>(v));
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

int usage(const std::string& message) {
    std::fprintf(stderr, "deixis tune: %s\n", message.c_str());
    return kExitUsage;
}

bool write(const fs::path& path, const std::string& text) {
    std::string error;
    if (game::writeFile(path.string(), text, &error)) return true;
    std::fprintf(stderr, "deixis tune: %s\n", error.c_str());
    return false;
}

// --- Ctrl-C: the step files on disk are complete; say exactly what they keep, then stop ---------------

char gInterruptMessage[1024] = "\ndeixis tune: interrupted before the first step was complete: nothing was kept\n";

void onInterrupt(int) {
    const ssize_t ignored = ::write(2, gInterruptMessage, std::strlen(gInterruptMessage));
    (void)ignored;
    _exit(130);
}

void keepInterruptMessage(const TunePlan& plan, std::size_t steps, int runs) {
    std::snprintf(gInterruptMessage, sizeof gInterruptMessage,
                  "\ndeixis tune: interrupted: %s/steps.jsonl and steps.csv keep the %zu complete step%s (%d runs); the step "
                  "being played is dropped. Continue with: deixis tune --resume %s\n",
                  plan.out.c_str(), steps, steps == 1 ? "" : "s", runs, shellWord(plan.out).c_str());
}

// --- the steps and their files ---------------------------------------------------------------------------

struct StepRecord {
    TuneStep step;
    std::uint64_t seed = 0;
    std::string reason;
};

std::string stepFilesJsonl(const TunePlan& plan, const std::vector<StepRecord>& steps) {
    std::string out;
    std::vector<TuneStep> sofar;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const StepRecord& s = steps[i];
        sofar.push_back(s.step);
        int pr = 0, pw = 0;
        for (const TuneStep& t : sofar)
            if (t.value == s.step.value) pr += t.runs, pw += t.wins;
        const auto [lo, hi] = wilson95(s.step.wins, s.step.runs);
        const auto [plo, phi] = wilson95(pw, pr);
        nlohmann::ordered_json j;
        j["step"] = i;
        j["value"] = s.step.value;
        j["value_text"] = valueText(plan.param, s.step.value);
        j["runs"] = s.step.runs;
        j["wins"] = s.step.wins;
        j["win_rate"] = s.step.runs ? static_cast<double>(s.step.wins) / s.step.runs : 0.0;
        j["win_rate_ci95"] = {lo, hi};
        j["pooled_runs"] = pr;  // every run at this value so far
        j["pooled_wins"] = pw;
        j["pooled_ci95"] = {plo, phi};
        j["seed"] = s.seed;
        j["reason"] = s.reason;
        out += j.dump() + "\n";
    }
    return out;
}

std::string stepFilesCsv(const std::string& jsonl) {
    std::string out = "step,value,runs,wins,win_rate,win_rate_lo,win_rate_hi,pooled_runs,pooled_wins,pooled_lo,pooled_hi,seed\n";
    std::istringstream in(jsonl);
    for (std::string line; std::getline(in, line);) {
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
        char row[320];
        std::snprintf(row, sizeof row, "%d,%s,%d,%d,%.4f,%.4f,%.4f,%d,%d,%.4f,%.4f,%llu\n", j["step"].get<int>(),
                      j["value_text"].get<std::string>().c_str(), j["runs"].get<int>(), j["wins"].get<int>(),
                      j["win_rate"].get<double>(), j["win_rate_ci95"][0].get<double>(), j["win_rate_ci95"][1].get<double>(),
                      j["pooled_runs"].get<int>(), j["pooled_wins"].get<int>(), j["pooled_ci95"][0].get<double>(),
                      j["pooled_ci95"][1].get<double>(), static_cast<unsigned long long>(j["seed"].get<std::uint64_t>()));
        out += row;
    }
    return out;
}

bool writeSteps(const TunePlan& plan, const std::vector<StepRecord>& steps) {
    const std::string jsonl = stepFilesJsonl(plan, steps);
    const fs::path out(plan.out);
    return write(out / "steps.jsonl", jsonl) && write(out / "steps.csv", stepFilesCsv(jsonl));
}

// --- playing at a value ------------------------------------------------------------------------------------

/// The level's files with `key` set to `value` (the very text tuned.lvl gets); brains are shared, and
/// compiled again only when the key sizes their working memory.
std::unique_ptr<game::RunFiles> filesAt(const game::RunFiles& base, const std::string& key, double value) {
    return withLevelKey(base, key, valueText(key, value), nullptr);
}

/// How a tune plays its sweeps: on `jobs` threads here, or fanned out (--sshlogin) as shards.
struct HowToPlay {
    int jobs = 1;
    FanOut fan;
    int step = 0;  // sweeps played so far (a fan-out's folder number)
};

/// Plays `runs` runs at `value` with sweep seed `seed` (sweep_run's runs): the number won.
std::optional<int> playAt(const TunePlan& plan, const game::RunFiles& base, double value, int runs, std::uint64_t seed,
                          HowToPlay& how) {
    std::vector<std::unique_ptr<game::RunFiles>> levels;
    levels.push_back(filesAt(base, plan.param, value));
    if (!levels.back()) {
        std::fprintf(stderr, "deixis tune: %s = %s cannot be played\n", plan.param.c_str(), valueText(plan.param, value).c_str());
        return std::nullopt;
    }
    SweepPlan sweep;
    sweep.levels = {plan.level};
    sweep.runs = runs;
    sweep.seed = seed;
    sweep.ticks = plan.ticks;
    sweep.players = plan.players;
    if (how.fan.on())
        return playShards(how.fan, {how.step++, plan.level, plan.param, valueText(plan.param, value), runs, seed, plan.ticks, plan.players});
    int wins = 0;
    for (const RunRecord& r : playSweep(sweep, levels, how.jobs)) wins += r.line["outcome"] == "completed";
    return wins;
}

// --- reading a tune back for --resume ------------------------------------------------------------------

std::optional<TunePlan> readPlan(const std::string& dir, std::vector<StepRecord>& steps) {
    const fs::path d(dir);
    const std::optional<std::string> text = game::readFile((d / "tune.json").string());
    if (!text) {
        usage(dir + ": not a tune directory (no tune.json)");
        return std::nullopt;
    }
    TunePlan p;
    try {
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(*text);
        p.level = j.at("level");
        p.param = j.at("param");
        p.spec.lo = j.at("range")[0];
        p.spec.hi = j.at("range")[1];
        p.spec.target = j.at("target");
        p.spec.tolerance = j.at("tolerance");
        p.spec.runsPerStep = j.at("runs_per_step");
        p.spec.maxRuns = j.at("max_runs");
        p.seed = j.at("seed");
        p.ticks = j.at("ticks");
        p.verifyRuns = j.at("verify_runs");
        p.players = j.value("players", 1);
        p.levelHash = j.at("level_hash");
        const std::optional<std::string> lines = game::readFile((d / "steps.jsonl").string());
        std::istringstream in(lines.value_or(""));
        for (std::string line; std::getline(in, line);) {
            if (line.empty()) continue;
            const nlohmann::ordered_json s = nlohmann::ordered_json::parse(line);
            steps.push_back({{s.at("value"), s.at("runs"), s.at("wins")}, s.at("seed"), s.at("reason")});
        }
    } catch (const nlohmann::json::exception& e) {
        usage(dir + ": unreadable tune files: " + e.what());
        return std::nullopt;
    }
    p.out = dir;
    return p;
}

/// The stored steps must be the ones this search asks for, in order (else the files are of another tune).
std::string stepsMismatch(const TunePlan& plan, const std::vector<StepRecord>& steps) {
    std::vector<TuneStep> sofar;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const TuneDecision d = nextTuneStep(plan.spec, sofar);
        if (d.verdict != TuneVerdict::Measure || d.value != steps[i].step.value || d.runs != steps[i].step.runs ||
            steps[i].seed != runSeed(plan.seed, kStepSeedBase + static_cast<int>(i)))
            return "step " + std::to_string(i) + " of steps.jsonl is not the step the search asks for there";
        sofar.push_back(steps[i].step);
    }
    return {};
}

// --- the options -------------------------------------------------------------------------------------------

/// The key must be a numeric header key; its schema range bounds --range. Empty when fine.
std::string keyProblem(const std::string& key) {
    if (game::headerKeyRange(key)) return {};
    if (!game::headerKeyType(key)) {
        game::Level scratch;
        const std::optional<game::KeyProblem> p = game::setHeaderKey(scratch, key, "0");
        return "--param: " + (p ? p->message : "unknown key " + game::quoteToken(key));
    }
    return "--param " + game::quoteToken(key) + " is not a numeric level key (name, seed and brain.<kind> cannot be tuned)";
}

/// LO..HI from --range, or the default around the level's value (a quarter to four times it), both
/// inside the key's schema range.
std::string chooseRange(TunePlan& plan, const std::string& range, const game::Level& level) {
    const auto [minV, maxV] = *game::headerKeyRange(plan.param);
    const bool integer = game::headerKeyType(plan.param) == game::HeaderKeyType::Int;
    if (!range.empty()) {
        const std::size_t dots = range.find("..");
        char* end = nullptr;
        const std::string a = range.substr(0, dots), b = dots == std::string::npos ? "" : range.substr(dots + 2);
        plan.spec.lo = std::strtod(a.c_str(), &end);
        const bool okA = !a.empty() && *end == '\0';
        plan.spec.hi = std::strtod(b.c_str(), &end);
        if (dots == std::string::npos || !okA || b.empty() || *end != '\0' || !std::isfinite(plan.spec.lo) || !std::isfinite(plan.spec.hi))
            return "--range expects LO..HI (two numbers, e.g. 0.2..2), not " + game::quoteToken(range);
    } else {
        // The value as the file writes it ("0.9", not the float's 0.899999976...), so the ends are round too.
        const double v = std::stod(valueText(plan.param, game::headerKeyValue(level, plan.param)));
        if (v <= 0) return "--range is needed: " + plan.param + " is " + num(v) + " in the level, so there is no default range around it";
        plan.spec.lo = std::max(minV, integer ? std::floor(v / 4) : v / 4);
        plan.spec.hi = std::min(maxV, integer ? std::ceil(v * 4) : v * 4);
    }
    if (plan.spec.lo < minV || plan.spec.hi > maxV)
        return "--range " + num(plan.spec.lo) + ".." + num(plan.spec.hi) + " is outside the range of " + plan.param + " (" + num(minV) +
               ".." + num(maxV) + " in the level schema)";
    if (integer && (plan.spec.lo != std::round(plan.spec.lo) || plan.spec.hi != std::round(plan.spec.hi)))
        return "--range of " + plan.param + " must be whole numbers (it is an integer key)";
    return {};
}

// --- the search loop and what it leaves -------------------------------------------------------------

const char* verdictName(TuneVerdict v) {
    switch (v) {
        case TuneVerdict::Found: return "found";
        case TuneVerdict::Unreachable: return "unreachable";
        case TuneVerdict::NotMonotone: return "not_monotone";
        case TuneVerdict::BudgetSpent: return "budget_spent";
        case TuneVerdict::Measure: break;
    }
    return "running";
}

nlohmann::ordered_json rateJson(int wins, int runs) {
    const auto [lo, hi] = wilson95(wins, runs);
    nlohmann::ordered_json j;
    j["runs"] = runs;
    j["wins"] = wins;
    j["win_rate"] = runs ? static_cast<double>(wins) / runs : 0.0;
    j["win_rate_ci95"] = {lo, hi};
    return j;
}

/// DIR/tuned.lvl (or .tmx): the input file's text with only the key's value changed, checked by parsing
/// it back: the same level but for that key.
bool writeTunedLevel(const TunePlan& plan, const game::RunFiles& base, double value, std::string* written) {
    const game::LevelFormat format = game::levelFormatOf(plan.level);
    std::string error;
    const std::optional<std::string> text = game::withHeaderValue(base.levelBytes, format, plan.param, valueText(plan.param, value), &error);
    const fs::path path = fs::path(plan.out) / (format == game::LevelFormat::Tmx ? "tuned.tmx" : "tuned.lvl");
    if (text) {
        // Parsed where the original is, so the brains and tilesets it names resolve the same way.
        const game::LevelParse parse = game::parseLevelFile(*text, base.levelFound);
        game::Level expected = base.level;
        game::setHeaderKey(expected, plan.param, valueText(plan.param, value));
        if (!parse.level || game::headerValues(*parse.level) != game::headerValues(expected))
            error = "the edited level does not read back with only " + plan.param + " changed";
    }
    if (!error.empty()) {
        std::fprintf(stderr, "deixis tune: %s: %s\n", plan.level.c_str(), error.c_str());
        return false;
    }
    *written = path.string();
    return write(path, *text);
}

/// Plays the verification sweep and writes summary.json; prints the result. The exit code.
int finish(const TunePlan& plan, const game::RunFiles& base, const std::vector<StepRecord>& steps, const TuneDecision& d,
           HowToPlay& how, double seconds) {
    int used = 0;
    std::vector<TuneStep> plain;
    for (const StepRecord& s : steps) used += s.step.runs, plain.push_back(s.step);
    const bool found = d.verdict == TuneVerdict::Found;
    nlohmann::ordered_json summary;
    summary["level"] = plan.level;
    summary["param"] = plan.param;
    summary["range"] = {plan.spec.lo, plan.spec.hi};
    summary["target"] = plan.spec.target;
    summary["tolerance"] = plan.spec.tolerance;
    summary["verdict"] = verdictName(d.verdict);
    summary["reason"] = d.reason;
    summary["direction"] = d.direction > 0 ? "rises" : d.direction < 0 ? "falls" : "unknown";
    summary["value"] = d.value;
    summary["value_text"] = valueText(plan.param, d.value);
    summary["search"] = rateJson(d.wins, d.runs);
    summary["steps"] = steps.size();
    summary["runs_used"] = used;
    int total = used;
    std::string verifyLine;
    if (found) {
        const std::uint64_t seed = runSeed(plan.seed, kVerifySeedIndex);
        std::fprintf(stderr, "tune: verifying %s = %s with %d runs on fresh seeds\n", plan.param.c_str(),
                     valueText(plan.param, d.value).c_str(), plan.verifyRuns);
        const std::optional<int> wins = playAt(plan, base, d.value, plan.verifyRuns, seed, how);
        if (!wins) return kExitUsage;
        nlohmann::ordered_json v = rateJson(*wins, plan.verifyRuns);
        const auto [lo, hi] = wilson95(*wins, plan.verifyRuns);
        v["seed"] = seed;
        v["contains_target"] = lo <= plan.spec.target && plan.spec.target <= hi;
        summary["verification"] = v;
        total += plan.verifyRuns;
        verifyLine = "verification: " + rateText(*wins, plan.verifyRuns) + " of " + std::to_string(plan.verifyRuns) + " fresh runs (" +
                     (v["contains_target"].get<bool>() ? "contains " : "does NOT contain ") + num(plan.spec.target) + ")";
    }
    summary["total_runs"] = total;
    summary["seed"] = plan.seed;
    summary["players"] = plan.players;
    summary["wall_s"] = std::round(seconds * 10) / 10;
    TunePlot picture{plan.level + ": " + plan.param + " for a " + num(plan.spec.target * 100) + "% win rate", plan.param,
                     plan.spec.target, plan.spec.tolerance, found, d.value};
    std::string tuned;
    bool ok = write(fs::path(plan.out) / "summary.json", summary.dump(2) + "\n");
    ok = writeTunePlot((fs::path(plan.out) / "tune.png").string(), picture, plain) && ok;
    if (found) ok = writeTunedLevel(plan, base, d.value, &tuned) && ok;
    const std::string at = plan.param + " = " + valueText(plan.param, d.value);
    if (found) {
        std::printf("tune: %s wins %s of %d runs (%d steps, %d runs in the search, %.0f s)\n  %s\nwrote %s and %s/{steps.csv,steps.jsonl,tune.png,summary.json}\n",
                    at.c_str(), rateText(d.wins, d.runs).c_str(), d.runs, static_cast<int>(steps.size()), used, seconds,
                    verifyLine.c_str(), tuned.c_str(), plan.out.c_str());
        return ok ? kExitOk : kExitUsage;
    }
    std::fprintf(stderr, "deixis tune: %s: %s; best value %s wins %s of %d runs (%d runs used)\n",
                 d.verdict == TuneVerdict::Unreachable   ? "target unreachable"
                 : d.verdict == TuneVerdict::NotMonotone ? "no monotone response"
                                                         : "no value fitted",
                 d.reason.c_str(), at.c_str(), rateText(d.wins, d.runs).c_str(), d.runs, used);
    return ok ? kExitCheckFailed : kExitUsage;
}

int runTuneSearch(const TunePlan& plan, const game::RunFiles& base, std::vector<StepRecord> steps, HowToPlay& how) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<TuneStep> done;
    int used = 0;
    for (const StepRecord& s : steps) done.push_back(s.step), used += s.step.runs;
    if (!steps.empty())
        std::fprintf(stderr, "tune: resuming %s: %zu complete steps kept (%d runs)\n", plan.out.c_str(), steps.size(), used);
    keepInterruptMessage(plan, steps.size(), used);
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    for (;;) {
        const TuneDecision d = nextTuneStep(plan.spec, done);
        if (d.verdict != TuneVerdict::Measure) {
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            return finish(plan, base, steps, d, how, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        }
        const std::uint64_t seed = runSeed(plan.seed, kStepSeedBase + static_cast<int>(steps.size()));
        const std::optional<int> wins = playAt(plan, base, d.value, d.runs, seed, how);
        if (!wins) return kExitUsage;
        steps.push_back({{d.value, d.runs, *wins}, seed, d.reason});
        done.push_back(steps.back().step);
        used += d.runs;
        if (!writeSteps(plan, steps)) return kExitUsage;
        keepInterruptMessage(plan, steps.size(), used);
        std::fprintf(stderr, "tune: step %zu: %s = %s: %d/%d won, %s (%s); %d of %d runs used\n", steps.size(), plan.param.c_str(),
                     valueText(plan.param, d.value).c_str(), *wins, d.runs, rateText(*wins, d.runs).c_str(), d.reason.c_str(), used,
                     plan.spec.maxRuns);
    }
}

int runTune(int argc, char** argv) {
    CLI::App cli{"Finds the value of one numeric level key (--param) that makes the autopilot win --target of its runs:\n"
                 "the range ends and middle first (the direction of the effect), then a bracketing search on the win rate,\n"
                 "each step a sweep of fresh seeds, until a value's 95% Wilson interval lies inside target +- tolerance.\n"
                 "Writes DIR/tuned.lvl (the level with only that value changed), DIR/steps.csv and steps.jsonl, DIR/tune.png\n"
                 "and DIR/summary.json (with a verification sweep on seeds the search did not use). Exit 1 when the target\n"
                 "cannot be reached in the range. After Ctrl-C, --resume DIR goes on from the steps kept.",
                 "deixis tune"};
    TunePlan plan;
    std::string range, resume;
    HowToPlay how;
    how.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    CLI::Option* levelOpt = cli.add_option("level", plan.level, "level file (.lvl or .tmx)");
    CLI::Option* paramOpt = cli.add_option("--param", plan.param, "the level key to tune (generator_interval, monster_speed, hero_health, ...)");
    CLI::Option* rangeOpt = cli.add_option("--range", range, "LO..HI: values searched (default: a quarter to four times the level's value)");
    CLI::Option* targetOpt = cli.add_option("--target", plan.spec.target, "the win rate asked for, between 0 and 1 (e.g. 0.6)");
    CLI::Option* tolOpt = cli.add_option("--tolerance", plan.spec.tolerance, "the interval must lie inside target +- this (default 0.05)");
    CLI::Option* rpsOpt = cli.add_option("--runs-per-step", plan.spec.runsPerStep, "runs of a new value (default 64)")->check(CLI::Range(8, 100000));
    CLI::Option* maxOpt = cli.add_option("--max-runs", plan.spec.maxRuns, "runs of the search at most (default 2000; the verification is extra)")
                              ->check(CLI::Range(1, 10000000));
    CLI::Option* verifyOpt = cli.add_option("--verify-runs", plan.verifyRuns, "runs of the verification sweep (default and least 256)")
                                 ->check(CLI::Range(kVerifyRunsMin, 10000000));
    cli.add_option("--jobs", how.jobs, "worker threads, or with --sshlogin shards at once per host (default: all cores)")
        ->check(CLI::Range(1, 256));
    CLI::Option* seedOpt = cli.add_option("--seed", plan.seed, "seed S: every step's and the verification's seeds derive from it (default 1)");
    CLI::Option* ticksOpt = cli.add_option("--ticks", plan.ticks, "ticks per run at most (default: until decided)")->check(CLI::Range(1u, 100'000'000u));
    CLI::Option* playersOpt = cli.add_option("--players", plan.players, "heroes per run, 1..4, all on the autopilot (default 1)")
                                  ->check(CLI::Range(1, 4));
    CLI::Option* outOpt = cli.add_option("--out", plan.out, "output directory");
    cli.add_option("--sshlogin", how.fan.sshlogins, "LOGIN: play each step's sweep as shards through GNU parallel on this ssh "
                   "login (repeatable; ':' is this machine; --jobs shards at once per host)");
    cli.add_option("--shards", how.fan.shards, "shards per step with --sshlogin (default 8)")->check(CLI::Range(1, 4096));
    cli.add_option("--resume", resume, "DIR: continue the interrupted tune in DIR (only --jobs, --sshlogin, --shards with it)");
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "tune")) return *rc;

    std::vector<StepRecord> steps;
    if (!resume.empty()) {
        for (CLI::Option* o : {levelOpt, paramOpt, rangeOpt, targetOpt, tolOpt, rpsOpt, maxOpt, verifyOpt, seedOpt, ticksOpt, playersOpt, outOpt})
            if (o->count())
                return usage("--resume takes the tune's options from " + resume + "/tune.json: give only --jobs, --sshlogin or --shards with it");
        std::optional<TunePlan> p = readPlan(resume, steps);
        if (!p) return kExitUsage;
        plan = *p;
    } else {
        for (const auto& [o, what] : {std::pair{levelOpt, "a LEVEL"}, {paramOpt, "--param KEY"}, {targetOpt, "--target P"}, {outOpt, "--out DIR"}})
            if (!o->count()) return usage(std::string(what) + " is required (try deixis tune --help)");
    }
    if (const std::string why = keyProblem(plan.param); !why.empty()) return usage(why);
    plan.spec.name = plan.param;
    plan.spec.integer = game::headerKeyType(plan.param) == game::HeaderKeyType::Int;
    if (!(plan.spec.target > 0 && plan.spec.target < 1))
        return usage("--target " + num(plan.spec.target) + " is not a win rate: expected a number between 0 and 1 (e.g. 0.6)");
    if (!(plan.spec.tolerance > 0 && plan.spec.tolerance <= 0.5))
        return usage("--tolerance " + num(plan.spec.tolerance) + " is out of range: expected more than 0 and at most 0.5 (e.g. 0.05)");
    if (game::levelFormatOf(plan.level) == game::LevelFormat::Tmj)
        return usage(plan.level + ": JSON maps cannot be tuned with their layout kept; convert it to .tmx or .lvl (deixis level convert)");
    int rc = kExitOk;
    const std::unique_ptr<game::RunFiles> base = loadRun(plan.level, {}, false, &rc);
    if (!base) return rc;
    const std::string hash = game::hashHex(game::hashBytes(base->levelBytes));
    if (!resume.empty()) {
        if (hash != plan.levelHash)
            return usage(plan.level + " has changed since the tune in " + resume + " started (content hash " + hash + ", was " +
                         plan.levelHash + "): start a new tune");
        if (const std::string why = stepsMismatch(plan, steps); !why.empty()) return usage(resume + ": " + why);
    } else {
        if (const std::string why = chooseRange(plan, range, base->level); !why.empty()) return usage(why);
        if (const std::string why = tuneSpecProblem(plan.spec); !why.empty()) return usage(why);
        plan.levelHash = hash;
        if (!write(fs::path(plan.out) / "tune.json", planJson(plan).dump(2) + "\n") || !writeSteps(plan, steps)) return kExitUsage;
    }
    how.fan.jobsPerHost = how.jobs;
    how.fan.workDir = plan.out;
    how.step = static_cast<int>(steps.size());
    return runTuneSearch(plan, *base, std::move(steps), how);
}

const CommandRegistration kRegistration{{"tune", "find the value of a level key that gives a target win rate", runTune}};

}  // namespace
}  // namespace deixis::app
