// `deixis-bench level_memory`: time and peak memory of reading big zlib-compressed Tiled maps (1, 4, 32 layers).
#include "bench.hpp"
#include "cli/cli_parse.hpp"
#include "timer.hpp"

#include <files/files.hpp>
#include <files/process.hpp>
#include <level/level_file.hpp>
#include <level/tiled_map.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace deixis::bench {

namespace {

namespace fs = std::filesystem;

// One zlib layer of side x side cells: layer 0 is floor everywhere, layer k > 0 paints wall columns
// (one in 64, shifted per layer) and leaves the rest empty; the hero stands at tile 1,1, which no wall
// column reaches. Uniform rows compress ~1000:1, as real big maps' mostly empty layers do.
std::string layerData(int side, int k) {
    std::vector<std::uint32_t> gids(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), 0);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            std::uint32_t g = 0;
            if (k == 0) g = (x == 1 && y == 1) ? 5 : 1;  // floor; the hero tile
            else if (x >= 8 && x % 64 == 8 + k % 56) g = 2;
            gids[static_cast<std::size_t>(y) * static_cast<std::size_t>(side) + static_cast<std::size_t>(x)] = g;
        }
    std::string raw(gids.size() * 4, '\0');
    for (std::size_t i = 0; i < gids.size(); ++i)
        for (int b = 0; b < 4; ++b) raw[i * 4 + static_cast<std::size_t>(b)] = static_cast<char>((gids[i] >> (8 * b)) & 0xFFu);
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string packed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                  static_cast<uLong>(raw.size()), 9) != Z_OK)
        return {};
    packed.resize(size);
    return game::tiled::base64Encode(packed);
}

}  // namespace

std::string writeBigTmx(const std::string& path, int side, int layers) {
    std::ofstream out(path, std::ios::binary);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map version=\"1.8\" orientation=\"orthogonal\" renderorder=\"right-down\" width=\""
        << side << "\" height=\"" << side << "\" tilewidth=\"32\" tileheight=\"32\" infinite=\"0\">\n"
        << " <tileset firstgid=\"1\" name=\"big\" tilewidth=\"32\" tileheight=\"32\" tilecount=\"5\" columns=\"5\">\n"
        << "  <tile id=\"0\" type=\"floor\"/>\n  <tile id=\"1\" type=\"wall\"/>\n  <tile id=\"2\" type=\"door\"/>\n"
        << "  <tile id=\"3\" type=\"exit\"/>\n  <tile id=\"4\" type=\"hero\"/>\n </tileset>\n";
    for (int k = 0; k < layers; ++k) {
        const std::string data = layerData(side, k);
        if (data.empty()) return "zlib could not compress a layer";
        out << " <layer id=\"" << k + 1 << "\" name=\"layer" << k << "\" width=\"" << side << "\" height=\"" << side
            << "\">\n  <data encoding=\"base64\" compression=\"zlib\">" << data << "</data>\n </layer>\n";
    }
    out << "</map>\n";
    return out ? std::string() : "cannot write " + path;
}

namespace {

double peakRssBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

// The child's side: what `deixis level check` does to the file (read, parse with the design checks).
int parseOnly(const std::string& file) {
    const Stopwatch sw;
    std::string why;
    const std::optional<std::string> bytes = game::readFile(file, &why);
    if (!bytes) {
        std::fprintf(stderr, "deixis bench level_memory: %s\n", why.c_str());
        return kBenchCheckFailed;
    }
    const game::LevelParse parsed = game::parseLevelFile(*bytes, file, game::LevelChecks::Design);
    nlohmann::ordered_json j;
    j["seconds"] = sw.wallNs() / 1e9;
    j["cpu_seconds"] = sw.cpuNs() / 1e9;
    j["peak_rss_bytes"] = peakRssBytes();
    j["file_bytes"] = bytes->size();
    j["ok"] = parsed.level.has_value();
    j["first_diagnostic"] = parsed.diagnostics.empty() ? std::string() : ai::format(parsed.diagnostics.front());
    std::printf("%s\n", j.dump().c_str());
    return kBenchOk;
}

struct Case {
    int side = 0, layers = 0;
    nlohmann::ordered_json result;
};

// Writes each case's map, measures it in a fresh process (so one map's peak is not another's), removes it.
bool measureCases(std::vector<Case>& cases, bool json) {
    const fs::path dir = fs::temp_directory_path() / ("deixis-level-memory-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    bool ok = true;
    for (Case& c : cases) {
        const std::string file = (dir / ("big_" + std::to_string(c.side) + "_" + std::to_string(c.layers) + ".tmx")).string();
        if (const std::string err = writeBigTmx(file, c.side, c.layers); !err.empty()) {
            std::fprintf(stderr, "deixis bench level_memory: %s\n", err.c_str());
            ok = false;
            break;
        }
        if (!json) std::fprintf(stderr, "level_memory: %d x %d, %d layers\n", c.side, c.side, c.layers);
        game::ProgramOptions po;
        po.captureOutput = true;
        const game::ProgramResult r = game::runProgram({"/proc/self/exe", "level_memory", "--parse", file}, po);
        fs::remove(file);
        if (!r.ok()) {
            std::fprintf(stderr, "deixis bench level_memory: the measured child failed: %s%s\n", r.failure.c_str(), r.errors.c_str());
            ok = false;
            break;
        }
        c.result = nlohmann::ordered_json::parse(r.output, nullptr, false);
        c.result["bytes_per_cell"] = c.result.value("peak_rss_bytes", 0.0) / (static_cast<double>(c.side) * c.side);
    }
    fs::remove_all(dir);
    return ok;
}

int runCases(bool json) {
    std::vector<Case> cases;
    for (int s : {256, 4096})
        for (int l : {1, 4, 32}) cases.push_back({s, l, {}});
    if (!measureCases(cases, json)) return kBenchCheckFailed;
    nlohmann::ordered_json j, rows = nlohmann::ordered_json::array();
    for (const Case& c : cases) {
        nlohmann::ordered_json row{{"side", c.side}, {"layers", c.layers}};
        row.update(c.result);
        rows.push_back(row);
    }
    j["maps"] = rows;
    const nlohmann::ordered_json &one = cases[3].result, &many = cases[5].result;
    auto target = [](double value, double bar) { return nlohmann::ordered_json{{"value", value}, {"bar", bar}, {"met", value <= bar}}; };
    j["targets"] = {{"layers32_x_layers1_peak_rss", target(many.value("peak_rss_bytes", 0.0) / one.value("peak_rss_bytes", 1.0), 1.2)},
                    {"layers32_x_layers1_seconds", target(many.value("seconds", 0.0) / one.value("seconds", 1.0), 3.0)},
                    {"layers32_bytes_per_cell", target(many.value("bytes_per_cell", 0.0), 64.0)}};
    if (json) {
        std::printf("%s\n", j.dump(2).c_str());
        return kBenchOk;
    }
    for (const auto& row : rows)
        std::printf("%4d x %-4d %2d layers: %8.3f s  peak %7.1f MB  %6.1f bytes/cell  file %zu bytes  %s\n",
                    row["side"].get<int>(), row["side"].get<int>(), row["layers"].get<int>(), row.value("seconds", 0.0),
                    row.value("peak_rss_bytes", 0.0) / 1e6, row.value("bytes_per_cell", 0.0), row.value("file_bytes", std::size_t{0}),
                    row.value("ok", false) ? "ok" : row.value("first_diagnostic", std::string()).c_str());
    for (const auto& [name, t] : j["targets"].items())
        std::printf("target: %-34s %8.2f  bar <= %5.1f  %s\n", name.c_str(), t["value"].get<double>(), t["bar"].get<double>(),
                    t["met"].get<bool>() ? "met" : "MISSED");
    return kBenchOk;
}

}  // namespace

int runLevelMemoryBench(int argc, char** argv) {
    CLI::App app{"deixis-bench level_memory: time and peak RSS of reading zlib-compressed Tiled maps of 1, 4 and 32 "
                 "layers at 4096x4096 and 256x256 (each in a fresh process, as `deixis level check` would)",
                 "deixis-bench level_memory"};
    bool json = false;
    std::string parse, write;
    int side = 0, layers = 1;
    app.add_flag("--json", json, "print one JSON object");
    app.add_option("--parse", parse, "read this map and print its figures (the measured child)");
    app.add_option("--write", write, "only write a generated map to this file (with --side and --layers)");
    app.add_option("--side", side, "with --write: tiles per side (1..4096)");
    app.add_option("--layers", layers, "with --write: tile layers (1..)");
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench level_memory")) return *rc;
    if (!parse.empty()) return parseOnly(parse);
    if (!write.empty()) {
        if (side < 1 || side > game::tiled::kMaxMapSide || layers < 1) {
            std::fprintf(stderr, "deixis bench level_memory: --side must be 1..4096 and --layers at least 1\n");
            return kBenchUsage;
        }
        const std::string err = writeBigTmx(write, side, layers);
        if (!err.empty()) std::fprintf(stderr, "deixis bench level_memory: %s\n", err.c_str());
        return err.empty() ? kBenchOk : kBenchCheckFailed;
    }
    return runCases(json);
}

}  // namespace deixis::bench
