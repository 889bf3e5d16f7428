// `deixis brain check|eval|dump`: thin CLI wrappers over the deixis_ai rule compiler (the app reads the files).
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "check_watch.hpp"
#include "command.hpp"
#include "deixis/ai/brain.hpp"
#include "files/files.hpp"

namespace deixis::app {
namespace {

const char* const kBrainHelp =
    "usage: deixis brain check [--watch] FILE...\n"
    "       deixis brain eval RULES FACTS [--engine batched|scalar|naive]\n"
    "       deixis brain dump FILE\n\n"
    "check  validate brain files (rules + declarations); one line per diagnostic on stderr,\n"
    "       `file:line:col: error|warning: message`; exit 1 if any error. --watch: check each file\n"
    "       again on every save, until Ctrl-C (exit 0).\n"
    "eval   RULES: a rule file (no declarations needed); FACTS: ground facts `p(obj).` and `q.`.\n"
    "       The universe is every constant of FACTS. Prints every true atom of the closure (input\n"
    "       facts included), one `pred(obj).` per line, sorted by the byte order of the whole line.\n"
    "       --engine picks the executor (all give identical output; default batched).\n"
    "dump   print the compiled straight-line program of a brain file, then its goal network (the\n"
    "       network the game installs for it, at the default 8 slots).\n\n"
    "exit codes: 0 ok, 1 invalid file, 2 bad usage or unreadable file\n";

// Reads a whole file for a brain subcommand; unreadable: one line on stderr.
bool readInput(const char* path, std::string& out) {
    std::string why;
    std::optional<std::string> bytes = game::readFile(path, &why);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read file: %s\n", path, why.c_str());
        return false;
    }
    out = std::move(*bytes);
    return true;
}

void print(const std::vector<ai::Diagnostic>& ds) {
    for (const ai::Diagnostic& d : ds) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
}

/// Checks one brain file (rules and goal network): problems on stderr, a summary on stdout.
int checkBrain(const std::string& path) {
    std::string text;
    if (!readInput(path.c_str(), text)) return kExitUsage;
    ai::CompileOptions opt;
    opt.fileName = path;
    ai::Brain b = ai::loadBrain(text, opt);  // rules and goal network: catches precondition cycles too
    print(b.diagnostics);
    if (!b.ok()) return kExitCheckFailed;
    std::printf("%s: ok (%zu predicates, %zu rules, %zu instructions, %zu goals, %zu behaviors)\n", path.c_str(),
                b.spec.predicates.size(), b.program.rules.size(), b.program.instrs.size(), b.spec.goals.size(),
                b.spec.behaviors.size());
    return kExitOk;
}

int check(int argc, char** argv) {
    std::vector<std::string> files;
    bool watch = false;
    for (int i = 0; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--watch")) watch = true;
        else files.emplace_back(game::locate(argv[i]));  // the working directory's, else the data's
    }
    if (files.empty()) {
        std::fprintf(stderr, "deixis brain check: no FILE given\n%s", kBrainHelp);
        return kExitUsage;
    }
    if (watch) return recheckOnSave(files, [](const std::string& f) { return CheckResult{checkBrain(f), {f}}; });
    bool unreadable = false, invalid = false;
    for (const std::string& f : files) {
        const int rc = checkBrain(f);
        unreadable = unreadable || rc == kExitUsage;
        invalid = invalid || rc == kExitCheckFailed;
    }
    return unreadable ? kExitUsage : invalid ? kExitCheckFailed : kExitOk;
}

int eval(int argc, char** argv) {
    ai::EvalEngine engine = ai::EvalEngine::Batched;
    std::vector<const char*> files;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--engine" && i + 1 < argc) {
            std::string e = argv[++i];
            if (e == "batched") engine = ai::EvalEngine::Batched;
            else if (e == "scalar") engine = ai::EvalEngine::Scalar;
            else if (e == "naive") engine = ai::EvalEngine::Naive;
            else {
                std::fprintf(stderr, "deixis brain eval: unknown engine '%s' (batched, scalar, naive)\n", e.c_str());
                return kExitUsage;
            }
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "deixis brain eval: unknown option '%s'\n%s", a.c_str(), kBrainHelp);
            return kExitUsage;
        } else {
            files.push_back(argv[i]);
        }
    }
    if (files.size() != 2) {
        std::fprintf(stderr, "deixis brain eval: expected RULES FACTS\n%s", kBrainHelp);
        return kExitUsage;
    }
    std::string rules, facts;
    if (!readInput(files[0], rules) || !readInput(files[1], facts)) return kExitUsage;
    ai::EvalResult r = ai::evalRulesAndFacts(rules, files[0], facts, files[1], engine);
    print(r.diagnostics);
    if (!r.ok()) return kExitCheckFailed;
    std::string out;
    for (const std::string& l : r.lines) {
        out += l;
        out += '\n';
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return kExitOk;
}

int dump(int argc, char** argv) {
    if (argc != 1) {
        std::fprintf(stderr, "deixis brain dump: expected one FILE\n%s", kBrainHelp);
        return kExitUsage;
    }
    const std::string file = game::locate(argv[0]);  // the working directory's, else the data's
    std::string text;
    if (!readInput(file.c_str(), text)) return kExitUsage;
    ai::CompileOptions opt;
    opt.fileName = file;
    const ai::Brain b = ai::loadBrain(text, opt);  // what the game runs: rules and goal network
    print(b.diagnostics);
    if (!b.ok()) return kExitCheckFailed;
    std::printf("%% %zu live rules (%d dead removed), %zu instructions, %d shared prefixes, %d registers\n",
                b.program.rules.size(), b.program.deadRules, b.program.instrs.size(), b.program.sharedPrefixes,
                b.program.numRegisters);
    std::fputs(b.program.dump(b.spec).c_str(), stdout);
    std::printf("%% goal network (8 slots)\n%s", ai::describeGoalNetwork(b).c_str());
    return kExitOk;
}

int run(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(kBrainHelp, argc < 2 ? stderr : stdout);
        return argc < 2 ? kExitUsage : kExitOk;
    }
    std::string sub = argv[1];
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            std::fputs(kBrainHelp, stdout);
            return kExitOk;
        }
    if (sub == "check") return check(argc - 2, argv + 2);
    if (sub == "eval") return eval(argc - 2, argv + 2);
    if (sub == "dump") return dump(argc - 2, argv + 2);
    std::fprintf(stderr, "deixis brain: unknown subcommand '%s'\n%s", sub.c_str(), kBrainHelp);
    return kExitUsage;
}

const CommandRegistration kRegistration{{"brain", "check brain files, evaluate rules over facts (brain --help)", &run}};

}  // namespace
}  // namespace deixis::app
