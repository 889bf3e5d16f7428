// Draws a level offscreen with the game's renderer and copies blocks of the picture out.
#include "level_picture.hpp"

#include "render/context.hpp"
#include "world/world.hpp"

namespace deixis::render {

std::optional<LevelPicture> renderLevelPicture(const game::Level& level, int tileSize, std::string* error) {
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
    LevelPicture out{readFramebuffer(context->gl(), width, height), renderer->camera()};
    context->present();
    return out;
}

void copyOpaque(const Image& from, int fromX, int fromY, Image& to, int toX, int toY, int width, int height) {
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            const Image::Rgba p = from.at(fromX + px, fromY + py);
            const std::size_t o = (static_cast<std::size_t>(toY + py) * static_cast<std::size_t>(to.width) +
                                   static_cast<std::size_t>(toX + px)) * 4;
            to.rgba[o] = p.r;
            to.rgba[o + 1] = p.g;
            to.rgba[o + 2] = p.b;
            to.rgba[o + 3] = 255;
        }
}

}  // namespace deixis::render
