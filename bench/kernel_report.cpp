// The kernel benchmark's report: the issues' targets, one JSON object, or the table with target lines.
#include "kernel_bench.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>

namespace deixis::bench {

namespace {

std::string fmtNs(double ns) {
    char buf[64];
    if (ns >= 1e6)
        std::snprintf(buf, sizeof buf, "%.3f ms", ns / 1e6);
    else if (ns >= 1e4)
        std::snprintf(buf, sizeof buf, "%.2f us", ns / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.1f ns", ns);
    return buf;
}

std::string fmtRatio(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, x >= 100 ? "%.0fx" : "%.2fx", x);
    return buf;
}

const Row* findRow(const KernelReport& r, const std::string& engine) {
    for (const Row& row : r.rows)
        if (row.r.engine == engine && row.r.ok) return &row;
    return nullptr;
}

double part(const Row& row, const std::string& name) {
    for (const auto& [key, value] : row.parts)
        if (key == name) return value;
    return -1;
}

// The targets are stated for the headline case; other sizes report no verdict.
bool headlineCase(const KernelOptions& o) {
    const WorkloadSpec d;
    return o.spec.npcs == 10000 && o.spec.rules == d.rules && o.spec.conjuncts == d.conjuncts && o.spec.slots == d.slots &&
           o.spec.basePredicates == d.basePredicates;
}

nlohmann::ordered_json rowJson(const KernelReport& r, const Row& row) {
    const Row* b = findRow(r, "batched");
    const Row* clipsE2e = findRow(r, "clips_end_to_end");
    nlohmann::ordered_json e;
    e["engine"] = row.r.engine;
    if (!row.r.ok) {
        e["error"] = row.r.error;
        e["method"] = row.r.method;
        return e;
    }
    e["ns_per_npc_tick"] = row.r.nsPerNpcTick;
    e["cpu_ns_per_npc_tick"] = row.r.cpuNsPerNpcTick;
    if (row.inputNs >= 0) e["input_ns_per_npc_tick"] = row.inputNs;
    if (row.inputCpuNs >= 0) e["input_cpu_ns_per_npc_tick"] = row.inputCpuNs;
    for (const auto& [key, value] : row.parts) e[key] = value;
    if (!row.peer) e["npcs"] = row.npcs;
    e["npc_ticks"] = row.r.npcTicks;
    e["verified_npc_ticks"] = row.r.verifiedNpcTicks;
    e["mismatches"] = row.r.mismatches;
    if (b) e["x_batched"] = row.r.nsPerNpcTick / b->r.nsPerNpcTick;
    if (const Row* floor = findRow(r, "floor")) e["x_floor_cpu"] = row.r.cpuNsPerNpcTick / floor->r.cpuNsPerNpcTick;
    if (row.r.engine == "end_to_end" && clipsE2e) {
        e["x_clips_end_to_end"] = clipsE2e->r.nsPerNpcTick / row.r.nsPerNpcTick;
        e["x_clips_end_to_end_cpu"] = clipsE2e->r.cpuNsPerNpcTick / row.r.cpuNsPerNpcTick;
    }
    e["method"] = row.r.method;
    return e;
}

}  // namespace

std::string cpuVectorExtensions() {
    std::string out;
    std::FILE* f = std::fopen("/proc/cpuinfo", "r");
    if (!f) return out;
    char line[8192];
    while (std::fgets(line, sizeof line, f)) {
        if (std::strncmp(line, "flags", 5) != 0) continue;
        char* colon = std::strchr(line, ':');
        for (char* tok = std::strtok(colon ? colon + 1 : line, " \n"); tok; tok = std::strtok(nullptr, " \n")) {
            const std::string t = tok;
            if (t.rfind("sse", 0) == 0 || t.rfind("ssse", 0) == 0 || t.rfind("avx", 0) == 0 || t == "fma")
                out += (out.empty() ? "" : " ") + t;
        }
        break;  // every core lists the same flags
    }
    std::fclose(f);
    return out;
}

std::vector<Target> kernelTargets(const KernelReport& r) {
    std::vector<Target> out;
    if (!headlineCase(*r.options)) return out;
    auto add = [&](std::string name, std::string text, double value, double bar, bool atMost) {
        out.push_back({std::move(name), std::move(text), value, bar, atMost, atMost ? value <= bar : value >= bar});
    };
    const Row* b = findRow(r, "batched");
    const Row* clips = findRow(r, "clips");
    const Row* swipl = findRow(r, "swipl");
    const Row* e2e = findRow(r, "end_to_end");
    if (const Row* floor = findRow(r, "floor")) {
        const double f = floor->r.cpuNsPerNpcTick;
        if (b) add("batched_x_floor", "rule kernel, batched / floor_ns_per_npc_tick", b->r.cpuNsPerNpcTick / f, 1.5, true);
        if (e2e) add("end_to_end_x_floor", "end to end / floor_ns_per_npc_tick", e2e->r.cpuNsPerNpcTick / f, 5, true);
    }
    if (b) {
        const double cpu = b->r.cpuNsPerNpcTick;
        add("batched_ns_per_npc_tick", "rule kernel, batched ns per NPC tick", cpu, 100, true);
        if (clips) add("x_clips", "rule kernel, clips / batched", clips->r.cpuNsPerNpcTick / cpu, 10000, false);
        if (swipl) add("x_swipl", "rule kernel, swipl / batched", swipl->r.cpuNsPerNpcTick / cpu, 10000, false);
        add("input_ns_per_npc_tick", "64 sensor masks written (setMasks), ns per NPC tick", b->inputCpuNs, 40, true);
    }
    if (r.small30Bytes > 0) add("brain30_bytes_per_npc", "AI state of a 30-predicate brain, bytes per NPC", static_cast<double>(r.small30Bytes), 1024, true);
    if (r.goals.ok) add("goals_ns_per_npc_tick", "100 goals x 3 preconditions, ns per NPC tick", r.goals.cpuNsPerNpcTick, 250, true);
    if (e2e) add("end_to_end_ns_per_npc_tick", "end to end (sensors, closure, goals, slots), ns per NPC tick", e2e->r.cpuNsPerNpcTick, 300, true);
    return out;
}

bool anyWrong(const KernelReport& r) {
    bool wrong = r.disagreeWithNaive > 0 || r.goals.mismatches > 0;
    for (const Row& row : r.rows) wrong = wrong || row.r.mismatches > 0;
    return wrong;
}

bool anyFailed(const KernelReport& r) {
    bool failed = !r.goals.ok || r.small30Bytes == 0;
    for (const Row& row : r.rows) failed = failed || !row.r.ok;
    return failed;
}

void printJson(const KernelReport& r) {
    const KernelOptions& o = *r.options;
    const Workload& w = *r.workload;
    nlohmann::ordered_json j;
    j["rules"] = o.spec.rules;
    j["conjuncts"] = o.spec.conjuncts;
    j["npcs"] = o.spec.npcs;
    j["slots"] = o.spec.slots;
    if (const Row* floor = findRow(r, "floor")) {
        j["floor_ns_per_npc_tick"] = floor->r.nsPerNpcTick;
        j["floor_cpu_ns_per_npc_tick"] = floor->r.cpuNsPerNpcTick;
    }
    j["cpu_vector_extensions"] = cpuVectorExtensions();
    j["scratch_bytes"] = r.scratchBytes;
    j["kept_predicates"] = r.keptPredicates;
    j["results"] = nlohmann::ordered_json::array();
    for (const Row& row : r.rows) j["results"].push_back(rowJson(r, row));
    j["ai_state_bytes_per_npc"] = r.ruleBytes + r.wmBytes;
    j["ai_state"] = {{"rule_registers_bytes", r.ruleBytes}, {"working_memory_bytes", r.wmBytes}, {"brain30_bytes_per_npc", r.small30Bytes}};
    nlohmann::ordered_json g;
    g["goal_predicates"] = r.goalSpec.goalPredicates;
    g["preconditions"] = r.goalSpec.preconditions;
    g["npcs"] = r.goalSpec.npcs;
    if (r.goals.ok) {
        g["ns_per_npc_tick"] = r.goals.nsPerNpcTick;
        g["cpu_ns_per_npc_tick"] = r.goals.cpuNsPerNpcTick;
        g["active_behaviors_per_npc"] = r.goals.activeBehaviorsPerNpc;
        g["verified_npc_ticks"] = r.goals.verifiedNpcTicks;
        g["mismatches"] = r.goals.mismatches;
    } else {
        g["error"] = r.goals.error;
    }
    j["goals"] = g;
    j["base_predicates"] = o.spec.basePredicates;
    j["derived_predicates"] = w.derivedPredicates;
    j["strata"] = w.strata;
    j["seed"] = o.spec.seed;
    j["ticks"] = o.spec.ticks;
    j["instructions"] = r.program->instrs.size();
    j["shared_prefixes"] = r.program->sharedPrefixes;
    j["disagree_with_naive"] = r.disagreeWithNaive;
    nlohmann::ordered_json tg = nlohmann::ordered_json::object();
    for (const Target& t : kernelTargets(r)) tg[t.name] = {{"value", t.value}, {"bar", t.bar}, {"met", t.met}};
    j["targets"] = tg;
    j["load_average"] = r.loadAverage;
    j["correct"] = !anyWrong(r);
    std::printf("%s\n", j.dump(2).c_str());
}

void printTable(const KernelReport& r) {
    const KernelOptions& o = *r.options;
    const Workload& w = *r.workload;
    const Row* b = findRow(r, "batched");
    const Row* clips = findRow(r, "clips");
    const Row* swipl = findRow(r, "swipl");
    std::printf("kernel: %d rules x %d conjuncts, %d base + %d derived predicates, %d strata, %d slots, seed %llu; %d "
                "instructions (%d shared prefixes)\n",
                o.spec.rules, o.spec.conjuncts, o.spec.basePredicates, w.derivedPredicates, w.strata, o.spec.slots,
                static_cast<unsigned long long>(o.spec.seed), static_cast<int>(r.program->instrs.size()), r.program->sharedPrefixes);
    std::printf("\n%-18s %12s %12s %11s %11s %11s %9s %6s  %s\n", "engine", "ns/NPC tick", "(cpu)", "x batched", "clips/this",
                "swipl/this", "NPC ticks", "wrong", "input ns/NPC tick");
    for (const Row& row : r.rows) {
        if (!row.r.ok) {
            std::printf("%-18s unavailable: %s\n", row.r.engine.c_str(), row.r.error.c_str());
            continue;
        }
        const double ns = row.r.nsPerNpcTick;
        std::printf("%-18s %12s %12s %11s %11s %11s %9d %6d  %s\n", row.r.engine.c_str(), fmtNs(ns).c_str(),
                    fmtNs(row.r.cpuNsPerNpcTick).c_str(), b ? fmtRatio(ns / b->r.nsPerNpcTick).c_str() : "-",
                    clips ? fmtRatio(clips->r.nsPerNpcTick / ns).c_str() : "-",
                    swipl ? fmtRatio(swipl->r.nsPerNpcTick / ns).c_str() : "-", row.r.npcTicks, row.r.mismatches,
                    row.inputNs >= 0 ? fmtNs(row.inputNs).c_str() : "");
    }
    std::printf("\nnpcs: project %d, naive %d; project executors disagreeing with naive: %d NPCs\n", o.spec.npcs,
                std::min(o.naiveNpcs, o.spec.npcs), r.disagreeWithNaive);
    for (const Row& row : r.rows)
        if (row.r.ok) std::printf("  %-18s %s\n", row.r.engine.c_str(), row.r.method.c_str());
    if (b)
        std::printf("\ninputs, 64 masks per NPC tick: setMasks %s (cpu %s; whole ticks from a 20 MB buffer %s, from "
                    "8-bit columns %s), writer().set %s, setMask %s\n",
                    fmtNs(b->inputNs).c_str(), fmtNs(b->inputCpuNs).c_str(), fmtNs(part(*b, "input_cold_ns_per_npc_tick")).c_str(),
                    fmtNs(part(*b, "input_bytes_ns_per_npc_tick")).c_str(),
                    fmtNs(part(*b, "input_writer_ns_per_npc_tick")).c_str(), fmtNs(part(*b, "input_set_mask_ns_per_npc_tick")).c_str());
    if (const Row* e2e = findRow(r, "end_to_end")) {
        std::printf("end to end, cpu: %s per NPC tick = input %s + closure %s + goals %s (each block's best), %.1f "
                    "active behaviors per NPC",
                    fmtNs(e2e->r.cpuNsPerNpcTick).c_str(), fmtNs(e2e->inputCpuNs).c_str(),
                    fmtNs(part(*e2e, "closure_cpu_ns_per_npc_tick")).c_str(),
                    fmtNs(part(*e2e, "goals_cpu_ns_per_npc_tick")).c_str(), part(*e2e, "active_behaviors_per_npc"));
        if (const Row* c = findRow(r, "clips_end_to_end"))
            std::printf("; clips_end_to_end %s, %s slower", fmtNs(c->r.cpuNsPerNpcTick).c_str(),
                        fmtRatio(c->r.cpuNsPerNpcTick / e2e->r.cpuNsPerNpcTick).c_str());
        std::printf("\n");
    }
    if (const Row* floor = findRow(r, "floor"))
        std::printf("floor_ns_per_npc_tick: %s (cpu %s): the same lane operations on a 4 KB window in L1; batched writes "
                    "back %d predicates from a %zu-byte scratch; cpu: %s\n",
                    fmtNs(floor->r.nsPerNpcTick).c_str(), fmtNs(floor->r.cpuNsPerNpcTick).c_str(), r.keptPredicates,
                    r.scratchBytes, cpuVectorExtensions().c_str());
    std::printf("AI state per NPC: %zu bytes (rule registers %zu + working memory %zu); 30-predicate brain: %zu bytes\n",
                r.ruleBytes + r.wmBytes, r.ruleBytes, r.wmBytes, r.small30Bytes);
    if (r.goals.ok)
        std::printf("goal propagation (%d goals x %d preconditions, %d NPCs): %s per NPC tick (cpu %s), %d active "
                    "behaviors per NPC, %d mismatches\n",
                    r.goalSpec.goalPredicates, r.goalSpec.preconditions, r.goalSpec.npcs, fmtNs(r.goals.nsPerNpcTick).c_str(),
                    fmtNs(r.goals.cpuNsPerNpcTick).c_str(), r.goals.activeBehaviorsPerNpc, r.goals.mismatches);
    else
        std::printf("goal propagation: unavailable: %s\n", r.goals.error.c_str());
    std::printf("load average during the run: %.2f (each figure: per tick, the best of several repetitions)\n", r.loadAverage);
    const std::vector<Target> targets = kernelTargets(r);
    if (targets.empty()) std::printf("targets: stated for --npcs 10000 and the default workload; none checked here\n");
    else std::printf("targets (times on the thread's CPU clock, beside the wall-clock figures above):\n");
    for (const Target& t : targets)
        std::printf("target: %-62s %10.2f  bar %s %5.1f  %s\n", t.text.c_str(), t.value, t.atMost ? "<=" : ">=", t.bar,
                    t.met ? "met" : "MISSED");
}

}  // namespace deixis::bench
