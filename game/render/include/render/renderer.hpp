// The GL 3.3 core renderer: draws a Scene (built from a const World) with instanced quads, a debug-line
// layer and a bitmap-font HUD. At most eight draw calls a frame whatever the number of monsters.
#pragma once

#include "render/camera.hpp"
#include "render/gl_api.hpp"
#include "render/label_layout.hpp"
#include "render/scene.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace deixis::game {
class World;
}

namespace deixis::render {

/// `text` broken into lines of at most `columns` characters, at spaces where it can (a word longer than
/// a line is cut); every line after the first starts with two spaces, so a wrapped message reads as one.
std::vector<std::string> wrapLines(std::string_view text, std::size_t columns);

/// Per-frame input the sim cannot give.
struct FrameInfo {
    float framesPerSecond = 0;  // measured by the caller (the sim has no clock); <= 0 hides it
    bool showHud = true;
    float animationSeconds = -1;  // cosmetic pulse phase; < 0 derives it from the HUD tick
};

/// What the last draw did, for tests and the frame benchmark.
struct RenderStats {
    int drawCalls = 0;
    int entityDrawCalls = 0;       // one per kind of shape present (walkers, items, blocks, bolts), not per entity
    std::size_t tileInstances = 0;
    std::size_t entityInstances = 0;
    std::size_t overlayInstances = 0;  // HUD panels, glyphs, labels
    std::size_t lineVertices = 0;      // of the debug lines added (addLine), leader lines not counted
    std::size_t calloutsPlaced = 0;    // callouts drawn (calloutBoxes), of them with a leader line:
    std::size_t leaderLines = 0;
    std::size_t calloutsDropped = 0;   // callouts left out for want of room
    unsigned glError = 0;          // glGetError after the frame (GL_NO_ERROR = 0)
};

class Renderer {
public:
    /// Compiles the shaders and creates buffers in the current context of `gl`. nullptr with a
    /// one-line reason (shader log included) on failure. The renderer must die before its context.
    static std::unique_ptr<Renderer> create(const GlApi& gl, std::string* error);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // --- Debug layer (the F1 overlay): in world metres, drawn on top of the next frame only. ---------
    /// A one-pixel line from a to b.
    void addLine(Point a, Point b, Colour colour);
    /// A short text label centred above `pos` (in the HUD font), always drawn where asked.
    void addLabel(Point pos, std::string_view text, Colour colour = palette::kHudText);
    /// A label about a body at `centre` (world metres, `bodyRadius` its half size) laid out with the other
    /// callouts of the frame (layoutCallouts): right above the body when there is room, else at the
    /// nearest free spot with a leader line to the body, else left out. Never two overlapping, never
    /// over a fixed label. Earlier calls get the room first: add the most important first.
    void addCallout(Point centre, float bodyRadius, std::string_view text, Colour colour = palette::kHudText);
    /// A filled rectangle over the world (heat maps), from `min` to `max` in world metres; alpha blends.
    void addRect(Point min, Point max, Colour colour);
    /// Screen-space UI on top of the HUD (the replay window's timeline and panels), in pixels from the
    /// top-left, for the next frame only: a filled rectangle, and a line of text in the HUD font at
    /// `scale` (hudFontScale for the HUD's size) whose top-left is (x, y).
    void addScreenPanel(float x, float y, float w, float h, Colour colour);
    void addScreenText(float x, float y, int scale, std::string_view text, Colour colour = palette::kHudText);

    /// Draws one frame of `scene` into a viewport of width x height pixels (the whole drawable),
    /// then clears the debug layer. Never changes the scene.
    void draw(const Scene& scene, int width, int height, const FrameInfo& frame);
    /// Builds the scene from a const world into the renderer's own buffer and draws it.
    void draw(const game::World& world, int width, int height, const FrameInfo& frame);

    /// Camera and statistics of the last draw.
    const Camera& camera() const { return camera_; }
    const RenderStats& stats() const { return stats_; }
    /// Where the last draw put its callouts, in screen pixels, in the order they were added (dropped
    /// ones left out).
    const std::vector<LabelBox>& calloutBoxes() const { return calloutBoxes_; }
    /// The scene of the last draw(World, ...) call.
    const Scene& scene() const { return scene_; }

private:
    explicit Renderer(const GlApi& gl) : gl_(gl) {}
    bool init(std::string* error);
    void pushText(std::vector<Instance>& out, float x, float y, int scale, std::string_view text, Colour colour) const;
    void buildHud(const Scene& scene, const FrameInfo& frame, int width, int height);
    void hudLabels();
    void hudCallouts(int scale, std::vector<LabelBox> taken);
    void hudBar(const Hud& hud, const FrameInfo& frame, float width, int scale);
    float hudPlayers(const Hud& hud, float textY, int s);  // co-op: every player's numbers; returns the x after them
    void hudStatus(const Hud& hud, float width, float height, int scale);
    void hudProblems(const Hud& hud, float width, float height, int scale);
    void hudMenu(const HudMenu& menu, float width, float height, int scale);  // menu_draw.cpp
    /// One draw call's instances: terrain, the four entity groups, then the overlay.
    struct Batch {
        const Instance* data = nullptr;
        std::size_t count = 0;
        int group = 0;
        std::size_t start = 0;  // in instances, into the frame's buffer
    };
    static constexpr int kBatchCount = 6;
    void clearFrame();
    void groupBatches(const Scene& scene, Batch (&batches)[kBatchCount]);
    void uploadBatches(Batch (&batches)[kBatchCount]);
    void drawBatch(const Batch& batch, const float* scale, const float* offset, float seconds);
    void drawLines(const float* scale, const float* offset);

    const GlApi& gl_;
    // One quad program per shader group: terrain, walkers, items, blocks, bolts, HUD/text (renderer.cpp).
    static constexpr int kGroupCount = 6;
    struct QuadProgram {
        unsigned program = 0;
        int uScale = -1, uOffset = -1, uTime = -1, uFont = -1;
    };
    QuadProgram quad_[kGroupCount];
    unsigned lineProgram_ = 0;
    int uLineScale_ = -1, uLineOffset_ = -1;
    unsigned quadVao_ = 0, cornerBuffer_ = 0, instanceBuffer_ = 0;
    unsigned lineVao_ = 0, lineBuffer_ = 0;
    unsigned fontTexture_ = 0;
    std::size_t instanceCapacity_ = 0, lineCapacity_ = 0;

    struct LineVertex {
        float x, y;
        Colour colour;
    };
    struct Label {
        Point pos;
        std::string text;
        Colour colour;
    };
    std::vector<LineVertex> lines_;
    std::vector<Label> labels_;
    struct Callout {
        Point centre;
        float bodyRadius;
        std::string text;
        Colour colour;
    };
    std::vector<Callout> callouts_;
    std::vector<LabelBox> calloutBoxes_;
    struct Rect {
        Point min, max;
        Colour colour;
    };
    std::vector<Rect> rects_;
    std::vector<Instance> screen_;          // addScreenPanel / addScreenText, drawn after the HUD
    std::vector<Instance> overlay_;         // screen-space HUD + labels, rebuilt every frame
    std::vector<Instance> sortedEntities_;  // the scene's entities regrouped by shader group
    Scene scene_;
    Camera camera_;
    RenderStats stats_;
};

}  // namespace deixis::render
