// Fuzz harnesses of the Tiled readers: TMX and JSON maps read as `level check` reads them, beside the shipped tileset.
#include <string>

#include "harness.hpp"
#include "level/level.hpp"
#include "level/level_file.hpp"
#include "level/tiled_map.hpp"

#ifndef DEIXIS_SOURCE_DIR
#error "DEIXIS_SOURCE_DIR: the Tiled harnesses read the shipped tileset (cmake/Fuzz.cmake, tests/CMakeLists.txt define it)"
#endif

namespace deixis::fuzz {

namespace {

// Inputs are read as maps in tests/levels/, so the seeds' "../../assets/tiled/deixis.tsx" is the shipped
// tileset: mutations then reach layers, objects and properties instead of stopping at a missing tileset.
const std::string kLevels = std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/";
constexpr std::string_view kTileset = "../../assets/tiled/deixis.tsx";

/// The map's own diagnostics lie inside its text; a tileset's (another file, not mutated) still print
/// as one clean line.
void checkTiledDiagnostics(const std::vector<ai::Diagnostic>& diagnostics, std::string_view text, const std::string& file) {
    std::vector<ai::Diagnostic> own;
    for (const ai::Diagnostic& d : diagnostics) {
        if (d.file == file)
            own.push_back(d);
        else if (!printableLine(ai::format(d)))
            fail("diagnostic does not print as one clean line: " + ai::format(d));
    }
    checkDiagnostics(own, text, file);
}

void fuzzTiled(std::span<const std::uint8_t> bytes, const std::string& file, bool json) {
    const std::string_view text = asText(bytes);
    const game::LevelParse p = game::tiled::readTiledLevel(text, file, json, game::LevelChecks::Design);
    checkTiledDiagnostics(p.diagnostics, text, file);
    expect(p.level.has_value() == !ai::hasErrors(p.diagnostics), "a level exactly when there is no error");
    if (p.level) {
        expect(p.level->file == file, "Level::file is not the name it was read under");
        checkLevel(*p.level);
        // What `level convert` promises: the map the writer makes of the level reads back to the same
        // level, in either Tiled format, unless tiledMapLosses says why not (the writers never throw).
        for (const bool asJson : {false, true}) {
            const std::string written = asJson ? game::writeTmj(*p.level, kTileset) : game::writeTmx(*p.level, kTileset);
            if (!game::tiledMapLosses(*p.level, asJson ? game::LevelFormat::Tmj : game::LevelFormat::Tmx).empty()) continue;
            const game::LevelParse back = game::tiled::readTiledLevel(written, kLevels + (asJson ? "back.tmj" : "back.tmx"), asJson);
            if (!back.level) fail("the written map is refused: " + (back.diagnostics.empty() ? std::string() : ai::format(back.diagnostics[0])));
            expect(game::withoutOrigin(*back.level) == game::withoutOrigin(*p.level), "the written map reads back to another level");
        }
    }
    // The same bytes saved by a Windows editor: the same level, the same diagnostics at the same places.
    if (const std::string windows = asWindowsText(text); !windows.empty()) {
        const game::LevelParse w = game::tiled::readTiledLevel(windows, file, json, game::LevelChecks::Design);
        expectSameDiagnostics(p.diagnostics, w.diagnostics, "Tiled map with a BOM and CRLF");
        expect(p.level.has_value() == w.level.has_value(), "a BOM and CRLF change whether the map is valid");
        if (p.level) expect(describeLevel(*p.level) == describeLevel(*w.level), "a BOM and CRLF change the level");
    }
}

}  // namespace

void fuzzLevelTmx(std::span<const std::uint8_t> bytes) { fuzzTiled(bytes, kLevels + "fuzz.tmx", false); }
void fuzzLevelTmj(std::span<const std::uint8_t> bytes) { fuzzTiled(bytes, kLevels + "fuzz.tmj", true); }

}  // namespace deixis::fuzz
