// The behaviour strip chart of one monster over a replay: trace JSON per tick into gnuplot data blocks.
#include "replay_plot.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"
#include "files/gnuplot.hpp"
#include "replay/replay_run.hpp"

namespace deixis::app {

namespace {

/// What the chart shows, as gnuplot data lines.
struct Series {
    std::map<std::string, int> behaviors, goals;  // name -> row / column, in order of appearance
    std::string active, memory;                  // data blocks: "tick row", "tick slot handle"
    std::vector<std::string> strengths;          // per goal column: "tick strength" lines
    std::uint32_t first = 0, last = 0;
    std::string kind;
    int slots = 0;
};

int indexOf(std::map<std::string, int>& names, const std::string& name) {
    return names.emplace(name, static_cast<int>(names.size())).first->second;
}

/// One tick of NpcSystem::traceJson ({"entity", "kind", "mind": {slots, goals, resources, ...}}).
void addTick(Series& s, std::uint32_t tick, const nlohmann::json& trace) {
    if (!trace.is_object() || !trace.contains("mind") || !trace["mind"].is_object()) return;
    const nlohmann::json& mind = trace["mind"];
    if (s.kind.empty()) s.kind = trace.value("kind", "monster"), s.first = tick;
    s.last = tick;
    const std::string t = std::to_string(tick);
    std::map<std::string, bool> seen;
    if (!mind.contains("resources") || !mind.contains("goals") || !mind.contains("slots")) return;
    for (const nlohmann::json& r : mind["resources"]) {
        const std::string b = r.value("behavior", "");
        if (b.empty() || seen[b]) continue;
        seen[b] = true;
        s.active += t + " " + std::to_string(indexOf(s.behaviors, b)) + "\n";
    }
    for (const auto& [goal, strengths] : mind["goals"].items()) {
        double best = 0;
        for (const nlohmann::json& v : strengths) best = std::max(best, v.get<double>());
        const auto column = static_cast<std::size_t>(indexOf(s.goals, goal));
        if (s.strengths.size() <= column) s.strengths.resize(column + 1);
        s.strengths[column] += t + " " + std::to_string(best) + "\n";
    }
    s.slots = std::max(s.slots, static_cast<int>(mind["slots"].size()));
    for (const nlohmann::json& slot : mind["slots"])
        if (slot.value("handle", 0) != 0)
            s.memory += t + " " + std::to_string(slot.value("slot", 0)) + " " + std::to_string(slot.value("handle", 0)) + "\n";
}

std::string ytics(const std::map<std::string, int>& names) {
    std::string out = "(";
    for (const auto& [name, row] : names) out += (out.size() > 1 ? ", " : "") + game::gnuplotString(name) + " " + std::to_string(row);
    return out + ")";
}

std::string script(const Series& s, const std::string& title, const std::string& out) {
    // One data set per goal (two blank lines apart: gnuplot's `index`), so each draws as one line.
    std::string goalPlots, goalData;
    for (const auto& [goal, column] : s.goals) {
        goalPlots += std::string(goalPlots.empty() ? "" : ", ") + "$goals index " + std::to_string(column) +
                     " using 1:2 with steps lw 2 title " + game::gnuplotString(goal);
    }
    for (const std::string& d : s.strengths) goalData += d + "\n\n";
    const std::string range = "set xrange [" + std::to_string(s.first) + ":" + std::to_string(s.last) + "]\n";
    return "set terminal pngcairo size 1400,900 font 'sans,10' noenhanced\n"
           "set output " + game::gnuplotString(out) + "\n"
           "$active << EOD\n" + s.active + "EOD\n$goals << EOD\n" + goalData + "EOD\n$memory << EOD\n" + s.memory + "EOD\n"
           "set lmargin 14\nset rmargin 20\nset offsets graph 0, graph 0, graph 0.08, graph 0\n"
           "set multiplot layout 3,1 title " + game::gnuplotString(title) + "\n" + range +
           "set grid xtics\nset ylabel 'behaviour'\nset yrange [-0.5:" + std::to_string(s.behaviors.size()) + "-0.5]\n"
           "set ytics " + ytics(s.behaviors) + "\n"
           "plot $active using 1:2 with points pt 5 ps 0.35 lc rgb '#c03030' notitle\n"
           "set ylabel 'goal strength (best slot)'\nset yrange [0:*]\nset ytics auto\nset key outside right\n"
           "plot " + (goalPlots.empty() ? "0 notitle" : goalPlots) + "\n"
           "set ylabel 'working memory slot'\nset xlabel 'tick'\nset yrange [-0.5:" + std::to_string(std::max(1, s.slots)) + "-0.5]\n"
           "set ytics 1\nunset colorbox\nset palette defined (0 '#1f77b4', 1 '#ff7f0e', 2 '#2ca02c', 3 '#d62728', 4 '#9467bd', 5 '#8c564b', 6 '#e377c2', 7 '#17becf')\n"
           "plot $memory using 1:2:(int($3) % 8) with points pt 5 ps 0.35 lc palette notitle\n"
           "unset multiplot\n";
}

}  // namespace

int plotMonster(const std::string& file, const game::Replay& replay, const game::RunFiles& files, std::uint32_t npc,
                const std::string& out) {
    game::ReplayRunner run(replay, files.level, files.brains, {}, /*stopAtMismatch=*/true);
    Series s;
    while (!run.done()) {
        run.step();
        const std::string trace = run.sim().npcs().traceJson(run.world(), npc);
        if (!trace.empty()) addTick(s, run.report().ticks, nlohmann::json::parse(trace, nullptr, false));
    }
    if (!run.report().ok) {
        std::fprintf(stderr, "%s: error: desync at tick %u: this build does not reproduce the replay\n", file.c_str(),
                     run.report().mismatchTick);
        return kExitCheckFailed;
    }
    if (s.kind.empty()) {
        std::fprintf(stderr, "%s: error: entity %u is never a live monster with a mind in this replay\n", file.c_str(), npc);
        return kExitUsage;
    }
    const std::string title = s.kind + " #" + std::to_string(npc) + " in " + file + ", ticks " + std::to_string(s.first) +
                              "-" + std::to_string(s.last);
    std::string error;
    if (!game::runGnuplot(script(s, title, out), out, &error)) {
        std::fprintf(stderr, "deixis replay: error: %s\n", error.c_str());
        return kExitCheckFailed;
    }
    std::printf("wrote %s: %s, %zu behaviours, %zu goals\n", out.c_str(), title.c_str(), s.behaviors.size(), s.goals.size());
    return kExitOk;
}

}  // namespace deixis::app
