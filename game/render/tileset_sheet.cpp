// Draws the tileset sheet by building a world that holds one of every legend entry and cropping its tiles.
#include "render/tileset_sheet.hpp"

#include "level/level_file.hpp"
#include "level/level_schema.hpp"
#include "level_picture.hpp"

namespace deixis::render {

namespace {

/// World cell of sheet tile (column, row): every other cell, on the floor checkerboard's kFloor
/// squares ((x + y) even), so every tile has the same floor behind it and no neighbour touches it.
struct SheetCell {
    int x, y;
};
SheetCell sheetCell(int column, int row, int height) {
    const int y = height - 1 - row;
    return {2 * column + (y & 1), y};
}

/// A level with legend name i at sheet tile i: terrain as tiles, the hero as the start, the rest placed.
game::Level sheetLevel(int columns) {
    game::Level level;
    level.name = "tileset";
    level.height = game::tilesetRows(columns);
    level.width = 2 * columns + 1;
    level.tiles.assign(static_cast<std::size_t>(level.width * level.height), game::Tile::Floor);
    const auto names = game::legendNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const SheetCell c = sheetCell(static_cast<int>(i) % columns, static_cast<int>(i) / columns, level.height);
        game::Tile& tile = level.tiles[static_cast<std::size_t>(c.y * level.width + c.x)];
        switch (const game::LegendEntry e = names[i].entry; e.cell) {
            case game::Cell::Floor: break;
            case game::Cell::Wall: tile = game::Tile::Wall; break;
            case game::Cell::Door: tile = game::Tile::Door; break;
            case game::Cell::Exit: tile = game::Tile::Exit; break;
            case game::Cell::HeroStart:
                level.heroX = c.x;
                level.heroY = c.y;
                break;
            default: {
                game::Placement p;
                p.cell = e.cell;
                p.kind = e.kind;
                p.x = c.x;
                p.y = c.y;
                level.placements.push_back(p);
            }
        }
    }
    return level;
}

}  // namespace

std::optional<Image> renderTilesetSheet(int tileSize, int columns, std::string* error) {
    const game::Level level = sheetLevel(columns);
    const std::optional<LevelPicture> shot = renderLevelPicture(level, tileSize, error);
    if (!shot) return std::nullopt;
    Image sheet;
    sheet.width = columns * tileSize;
    sheet.height = level.height * tileSize;
    sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4, 0);
    for (std::size_t i = 0; i < game::legendNames().size(); ++i) {
        const int column = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
        const SheetCell c = sheetCell(column, row, level.height);
        const Point corner = shot->camera.worldToScreen({static_cast<float>(c.x), static_cast<float>(c.y + 1)});
        copyOpaque(shot->image, static_cast<int>(corner.x), static_cast<int>(corner.y), sheet, column * tileSize,
                   row * tileSize, tileSize, tileSize);
    }
    return sheet;
}

}  // namespace deixis::render
