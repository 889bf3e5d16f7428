// Fuzz harness of the level reader (parseLevel), and the checks of a parsed level the Tiled harnesses share.
#include <cstring>

#include "files/named_path.hpp"
#include "harness.hpp"
#include "level/level_schema.hpp"
#include "level/level.hpp"

namespace deixis::fuzz {

namespace {

constexpr std::string_view kFile = "fuzz.lvl";

}  // namespace

std::string describeLevel(const game::Level& l) {
    std::string out = l.name + '\n' + std::to_string(l.width) + 'x' + std::to_string(l.height) + ' ' +
                      std::to_string(l.heroX) + ',' + std::to_string(l.heroY) + '\n';
    for (game::Tile t : l.tiles) out += static_cast<char>('0' + static_cast<int>(t));
    for (const game::Placement& p : l.placements) {
        out += ' ' + std::to_string(static_cast<int>(p.cell)) + '/' + std::to_string(static_cast<int>(p.kind)) + '@' +
               std::to_string(p.x) + ',' + std::to_string(p.y);
        if (p.generatorInterval) out.append("i").append(reinterpret_cast<const char*>(&*p.generatorInterval), sizeof(float));
        if (p.generatorCap) out += "c" + std::to_string(*p.generatorCap);
    }
    for (std::size_t k = 0; k < l.brains.size(); ++k)
        out += '\n' + l.brains[k] + ' ' + std::to_string(l.brainPos[k].line) + ':' + std::to_string(l.brainPos[k].col);
    // GameParams key by key, as the level writers see it (every value that differs from its default);
    // its bytes would include padding.
    for (const auto& [key, value] : game::headerValues(l)) out += '\n' + key + '=' + value;
    for (const std::string& d : l.dependencies) out += '\n' + d;
    return out;
}

void checkLevel(const game::Level& l) {
    expect(l.width > 0 && l.height > 0, "a level without tiles");
    expect(l.tiles.size() == static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height),
           "tile count is not width * height");
    expect(l.heroX >= 0 && l.heroY >= 0 && l.heroX < l.width && l.heroY < l.height, "hero start outside the map");
    expect(l.tile(l.heroX, l.heroY) != game::Tile::Wall, "hero starts in a wall");
    for (const game::Placement& p : l.placements) {
        expect(p.x >= 0 && p.y >= 0 && p.x < l.width && p.y < l.height, "placement outside the map");
        expect(p.cell != game::Cell::Floor && p.cell != game::Cell::Wall && p.cell != game::Cell::Door &&
                   p.cell != game::Cell::Exit && p.cell != game::Cell::HeroStart,
               "terrain or the hero start listed as a placement");
    }
    for (std::size_t k = 0; k < l.brains.size(); ++k) {
        if (l.brains[k].empty()) continue;
        expect(game::namedPathTextError(l.brains[k]).empty(), "a level kept a brain path its own rule refuses");
        expect(l.brainPos[k].line > 0 && l.brainPos[k].col > 0, "a brain path without its position");
    }
    expect(l.params.wmSlots >= 1 && l.params.wmSlots <= 64, "wm_slots outside 1..64");
}

void fuzzLevel(std::span<const std::uint8_t> bytes) {
    const std::string_view text = asText(bytes);
    // With level check's design warnings: their positions must lie in the file like every other's.
    const game::LevelParse p = game::parseLevel(text, kFile, game::LevelChecks::Design);
    checkDiagnostics(p.diagnostics, text, kFile);
    expect(p.level.has_value() == !ai::hasErrors(p.diagnostics), "a level exactly when there is no error");
    if (p.level) {
        expect(p.level->file == kFile, "Level::file is not the name it was parsed under");
        checkLevel(*p.level);
    }
    // The same text saved by a Windows editor is the same level, with the same diagnostics at the same places.
    if (const std::string windows = asWindowsText(text); !windows.empty()) {
        const game::LevelParse w = game::parseLevel(windows, kFile, game::LevelChecks::Design);
        expectSameDiagnostics(p.diagnostics, w.diagnostics, "level with a BOM and CRLF");
        expect(p.level.has_value() == w.level.has_value(), "a BOM and CRLF change whether the level is valid");
        if (p.level) expect(describeLevel(*p.level) == describeLevel(*w.level), "a BOM and CRLF change the level");
    }
}

}  // namespace deixis::fuzz
