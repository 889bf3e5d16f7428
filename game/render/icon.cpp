// Draws the icon: a 2 x 2 tile level drawn the way the game draws every frame, cropped to the tiles.
#include "render/icon.hpp"

#include "level_picture.hpp"

namespace deixis::render {

namespace {

constexpr int kTiles = 2;  // the icon shows kTiles x kTiles tiles: big enough to read at 64 pixels

/// Hero and treasure on the top row, a grunt and a ghost on the bottom one (y = 0 is the bottom row).
game::Level iconLevel() {
    game::Level level;
    level.name = "icon";
    level.width = kTiles;
    level.height = kTiles;
    level.tiles.assign(static_cast<std::size_t>(kTiles * kTiles), game::Tile::Floor);
    level.heroX = 0;
    level.heroY = 1;
    auto place = [&](game::Cell cell, game::MonsterKind kind, int x, int y) {
        game::Placement p;
        p.cell = cell;
        p.kind = kind;
        p.x = x;
        p.y = y;
        level.placements.push_back(p);
    };
    place(game::Cell::Treasure, game::MonsterKind::Grunt, 1, 1);
    place(game::Cell::Monster, game::MonsterKind::Grunt, 1, 0);
    place(game::Cell::Monster, game::MonsterKind::Ghost, 0, 0);
    return level;
}

}  // namespace

std::optional<Image> renderIcon(int size, std::string* error) {
    if (size < kIconMinSize || size > kIconMaxSize) {
        if (error) *error = "the icon size must be " + std::to_string(kIconMinSize) + ".." + std::to_string(kIconMaxSize) + " pixels";
        return std::nullopt;
    }
    // An odd size draws the tiles at the next even zoom and crops: every icon is the same 2 x 2 room.
    const std::optional<LevelPicture> shot = renderLevelPicture(iconLevel(), (size + kTiles - 1) / kTiles, error);
    if (!shot) return std::nullopt;
    const Point corner = shot->camera.worldToScreen({0.0f, static_cast<float>(kTiles)});
    Image icon;
    icon.width = size;
    icon.height = size;
    icon.rgba.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4);
    copyOpaque(shot->image, static_cast<int>(corner.x), static_cast<int>(corner.y), icon, 0, 0, size, size);
    return icon;
}

}  // namespace deixis::render
