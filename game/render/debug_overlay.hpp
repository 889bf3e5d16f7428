// The F1 debug overlay of `deixis play`: a hook that fills the renderer's debug layer for a world.
#pragma once

namespace deixis::game {
class World;
}

namespace deixis::render {

class Renderer;

/// Draws debug lines and labels for `world` through renderer.addLine / addLabel (world metres).
/// Called once per frame while the overlay is on, before Renderer::draw.
using DebugOverlay = void (*)(const game::World& world, Renderer& renderer);

/// Installs the overlay F1 shows. The NPC system registers its own (working-memory slots as lines,
/// active behavior as a label) from an app source file with a static DebugOverlayRegistration, so
/// the play loop needs no change when it lands. nullptr restores the built-in one.
void setDebugOverlay(DebugOverlay overlay);
/// The installed overlay, or defaultDebugOverlay when none is.
DebugOverlay debugOverlay();

struct DebugOverlayRegistration {
    explicit DebugOverlayRegistration(DebugOverlay overlay) { setDebugOverlay(overlay); }
};

/// The built-in overlay, from what the world itself knows: each monster's kind (and "afraid") as a
/// label, its velocity as a short line, and a red line to the hero when it is within perception
/// radius with line of sight (what the default monster controller chases on).
void defaultDebugOverlay(const game::World& world, Renderer& renderer);

}  // namespace deixis::render
