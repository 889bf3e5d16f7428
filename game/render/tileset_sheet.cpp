// Draws the tileset sheet by building a world that holds one of every legend entry and cropping its tiles.
#include "render/tileset_sheet.hpp"

#include "level/level_file.hpp"
#include "level/level_schema.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "world/world.hpp"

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
    const game::World world(level);
    Scene scene;
    buildScene(world, scene);
    // Width fixes the zoom at tileSize pixels per tile; the height leaves room for the HUD bar the
    // camera always reserves (FrameInfo::showHud only hides its contents).
    const int width = level.width * tileSize;
    int height = level.height * tileSize;
    while (height - hudHeight(height) < level.height * tileSize) ++height;
    std::unique_ptr<RenderContext> context = createOsmesaContext(width, height, error);
    if (!context) return std::nullopt;
    std::unique_ptr<Renderer> renderer = Renderer::create(context->gl(), error);
    if (!renderer) return std::nullopt;
    FrameInfo frame;
    frame.showHud = false;
    frame.animationSeconds = 0;
    renderer->draw(scene, width, height, frame);
    const Image shot = readFramebuffer(context->gl(), width, height);
    context->present();

    Image sheet;
    sheet.width = columns * tileSize;
    sheet.height = level.height * tileSize;
    sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4, 0);
    const Camera& cam = renderer->camera();
    for (std::size_t i = 0; i < game::legendNames().size(); ++i) {
        const int column = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
        const SheetCell c = sheetCell(column, row, level.height);
        const Point corner = cam.worldToScreen({static_cast<float>(c.x), static_cast<float>(c.y + 1)});
        for (int py = 0; py < tileSize; ++py)
            for (int px = 0; px < tileSize; ++px) {
                const Image::Rgba p = shot.at(static_cast<int>(corner.x) + px, static_cast<int>(corner.y) + py);
                const std::size_t o = (static_cast<std::size_t>(row * tileSize + py) * static_cast<std::size_t>(sheet.width) +
                                       static_cast<std::size_t>(column * tileSize + px)) * 4;
                sheet.rgba[o] = p.r;
                sheet.rgba[o + 1] = p.g;
                sheet.rgba[o + 2] = p.b;
                sheet.rgba[o + 3] = 255;  // every tile is opaque: things are drawn on their floor
            }
    }
    return sheet;
}

}  // namespace deixis::render
