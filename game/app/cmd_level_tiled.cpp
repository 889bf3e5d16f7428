// `deixis level convert IN OUT` (.lvl <-> .tmx/.tmj) and `deixis level tileset OUT_DIR` (the Tiled tileset and its PNG).
#include "cmd_level_tiled.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "files/files.hpp"
#include "level/level_file.hpp"
#include "render/tileset_sheet.hpp"

namespace deixis::app {

namespace {

namespace fs = std::filesystem;

constexpr int kTileSize = 32;     // pixels per tile of the shipped tileset
constexpr int kTileColumns = 8;   // 19 legend names -> 8 x 3 tiles

/// The shipped tileset as a path relative to the directory `out` will be written in (absolute when
/// there is no relative path, e.g. another drive), with '/' separators as Tiled writes them.
std::string tilesetSourceFor(const std::string& out) {
    std::error_code ec;
    const fs::path tileset = fs::weakly_canonical(game::shippedTilesetPath(), ec);
    const fs::path dir = fs::weakly_canonical(fs::absolute(out, ec).parent_path(), ec);
    const fs::path rel = tileset.lexically_relative(dir);
    return (rel.empty() ? tileset : rel).generic_string();
}

/// Which tileset a converted map names, and what `level convert` says about it.
struct TilesetChoice {
    std::string source;  // as written into the map
    std::string said;    // "tileset: ..." line
    bool ok = true;      // false: --copy-tileset could not put a copy there (said holds why)
};

/// A copy of the shipped tileset beside OUT is preferred (the map keeps working when its folder moves);
/// --copy-tileset makes that copy. Otherwise the map names the project's copy, relative to OUT.
TilesetChoice chooseTileset(const std::string& out, bool copy) {
    const fs::path shippedTsx = game::shippedTilesetPath();
    const fs::path shippedPng = shippedTsx.parent_path() / "deixis.png";
    std::error_code ec;
    const fs::path dir = fs::absolute(out, ec).parent_path();
    const fs::path besideTsx = dir / "deixis.tsx", besidePng = dir / "deixis.png";
    const std::optional<std::string> tsx = game::readFile(shippedTsx.string()), png = game::readFile(shippedPng.string());
    const std::optional<std::string> hereTsx = game::readFile(besideTsx.string()), herePng = game::readFile(besidePng.string());
    const std::string project = tilesetSourceFor(out);
    if (!tsx || !png) return {project, "tileset: " + project + " (the project's; its copy in assets/tiled/ is unreadable)"};
    const bool tsxSame = hereTsx && *hereTsx == *tsx, pngSame = herePng && *herePng == *png;
    if (tsxSame && pngSame) return {"deixis.tsx", "tileset: deixis.tsx beside the map (a copy of the shipped one)"};
    const bool foreign = (hereTsx && !tsxSame) || (herePng && !pngSame);
    if (copy) {
        if (foreign)
            return {project, besideTsx.string() + ": error: a deixis.tsx or deixis.png that differs from the shipped tileset " +
                                 "is in the way (not overwritten)", false};
        std::string why;
        if (!game::writeFile(besideTsx.string(), *tsx, &why) || !game::writeFile(besidePng.string(), *png, &why)) return {project, why, false};
        return {"deixis.tsx", "tileset: deixis.tsx beside the map (copied there: --copy-tileset)"};
    }
    if (foreign)
        return {project, "tileset: " + project + " (the project's: the deixis.tsx or deixis.png beside the map differs from the shipped tileset)"};
    return {project, "tileset: " + project + " (the project's, by a relative path: moving the map breaks it; --copy-tileset puts a copy beside the map)"};
}

/// Prints diagnostics; true when there is an error among them.
bool report(const std::vector<ai::Diagnostic>& diagnostics) {
    bool failed = false;
    for (const ai::Diagnostic& d : diagnostics) {
        std::fprintf(stderr, "%s\n", ai::format(d).c_str());
        failed = failed || d.severity == ai::Severity::Error;
    }
    return failed;
}

}  // namespace

int runLevelConvert(int argc, char** argv) {
    CLI::App cli{"Converts a level between the .lvl text format and Tiled maps (.tmx XML, .tmj/.json JSON),\n"
                 "by the extensions of IN and OUT. Tiled maps are written on the shipped tileset: a copy of it\n"
                 "beside OUT (deixis.tsx + deixis.png) when there is one or --copy-tileset makes it, else the\n"
                 "project's assets/tiled/deixis.tsx by a path relative to OUT; it says which. The result is\n"
                 "checked to read back to the same level before it is written.",
                 "deixis level convert"};
    std::string in, out;
    bool copyTileset = false;
    cli.add_option("IN", in, "level to read (.lvl, .tmx, .tmj, .json)")->required();
    cli.add_option("OUT", out, "file to write (.lvl, .tmx, .tmj, .json)")->required();
    cli.add_flag("--copy-tileset", copyTileset,
                 "Tiled OUT: copy the shipped tileset (deixis.tsx, deixis.png) beside OUT and name that copy, so "
                 "the map keeps working when its folder moves");
    if (std::optional<int> rc = parseCommandLine(cli, argc, argv, "level convert")) return *rc;
    in = game::locate(in);  // the working directory's, else the data's (a shipped level)

    std::string why;
    const std::optional<std::string> bytes = game::readFile(in, &why);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read file: %s\n", in.c_str(), why.c_str());
        return kExitUsage;
    }
    game::LevelParse parsed = game::parseLevelFile(*bytes, in);
    if (report(parsed.diagnostics) || !parsed.level) return kExitCheckFailed;
    const game::Level& level = *parsed.level;

    std::string text, tilesetLine;
    const game::LevelFormat format = game::levelFormatOf(out);
    if (format == game::LevelFormat::Lvl) {
        const std::vector<std::string> losses = game::levelTextLosses(level);
        for (const std::string& loss : losses)
            std::fprintf(stderr, "%s: error: a .lvl file cannot say this: %s\n", ai::printable(out).c_str(), ai::printable(loss).c_str());
        if (!losses.empty()) return kExitCheckFailed;
        text = game::writeLevelText(level);
    } else {
        const std::vector<std::string> losses = game::tiledMapLosses(level, format);
        for (const std::string& loss : losses)
            std::fprintf(stderr, "%s: error: a Tiled map cannot say this: %s\n", ai::printable(out).c_str(), ai::printable(loss).c_str());
        if (!losses.empty()) return kExitCheckFailed;
        const TilesetChoice tileset = chooseTileset(out, copyTileset);
        if (!tileset.ok) {
            std::fprintf(stderr, "%s\n", tileset.said.c_str());
            return kExitUsage;
        }
        tilesetLine = tileset.said;
        text = format == game::LevelFormat::Tmx ? game::writeTmx(level, tileset.source) : game::writeTmj(level, tileset.source);
    }
    // Read the result back (Tiled maps find the tileset relative to OUT) before anything is written.
    const game::LevelParse back = game::parseLevelFile(text, out);
    if (!back.level || !(game::withoutOrigin(*back.level) == game::withoutOrigin(level))) {
        report(back.diagnostics);
        std::fprintf(stderr, "%s: error: the converted level does not read back the same (a bug in deixis)\n", out.c_str());
        return kExitCheckFailed;
    }
    if (!game::writeFile(out, text, &why)) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return kExitUsage;
    }
    std::printf("converted %s -> %s (%d x %d, %zu objects)\n", in.c_str(), out.c_str(), level.width, level.height,
                level.placements.size());
    if (!tilesetLine.empty()) std::printf("%s\n", tilesetLine.c_str());
    return kExitOk;
}

int runLevelTileset(int argc, char** argv) {
    CLI::App cli{"Writes the Tiled tileset of the legend: OUT_DIR/deixis.tsx (one tile per legend name,\n"
                 "its class naming the entry) and OUT_DIR/deixis.png (each tile drawn by the game's renderer\n"
                 "through OSMesa). The shipped copy in assets/tiled/ is made by: deixis level tileset assets/tiled",
                 "deixis level tileset"};
    std::string dir;
    cli.add_option("OUT_DIR", dir, "directory to write deixis.tsx and deixis.png into")->required();
    if (std::optional<int> rc = parseCommandLine(cli, argc, argv, "level tileset")) return *rc;

    std::string why;
    const std::optional<render::Image> sheet = render::renderTilesetSheet(kTileSize, kTileColumns, &why);
    if (!sheet) {
        std::fprintf(stderr, "deixis level tileset: error: cannot render the tileset: %s\n", why.c_str());
        return kExitUsage;
    }
    const std::string png = (fs::path(dir) / "deixis.png").string();
    const std::string tsx = (fs::path(dir) / "deixis.tsx").string();
    if (!render::writePng(png, *sheet, &why) || !game::writeFile(tsx, game::writeTsx("deixis.png", kTileSize, kTileColumns), &why)) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return kExitUsage;
    }
    std::printf("wrote %s and %s (%d x %d pixels)\n", tsx.c_str(), png.c_str(), sheet->width, sheet->height);
    return kExitOk;
}

}  // namespace deixis::app
