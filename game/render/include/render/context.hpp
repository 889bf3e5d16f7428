// A GL 3.3 core context to render into: an SDL2 window or an offscreen OSMesa buffer, behind one interface.
#pragma once

#include "render/gl_api.hpp"

#include <memory>
#include <string>

namespace deixis::render {

/// Where frames go. Kept this small on purpose: OSMesa is gone from Mesa 25.1, and an
/// EGL-surfaceless context must be able to replace it by implementing these few calls.
class RenderContext {
public:
    virtual ~RenderContext() = default;
    RenderContext() = default;
    RenderContext(const RenderContext&) = delete;
    RenderContext& operator=(const RenderContext&) = delete;

    /// Drawable size in pixels (a window's can change after a resize; query it every frame).
    virtual int width() const = 0;
    virtual int height() const = 0;
    /// Entry points of this context, loaded once at creation.
    virtual const GlApi& gl() const = 0;
    /// Ends a frame: swaps the window buffers, or glFinish so the offscreen buffer holds the pixels.
    /// Read pixels for a screenshot before present() in a window (the back buffer is undefined after it).
    virtual void present() = 0;
    /// "OSMesa" or "SDL2 window", plus the GL_RENDERER string: for the user and for logs.
    virtual std::string description() const = 0;
};

/// Offscreen OSMesa core-profile 3.3 context with its own RGBA pixel buffer of width x height.
/// Returns nullptr and a one-line reason in *error when Mesa cannot make one.
std::unique_ptr<RenderContext> createOsmesaContext(int width, int height, std::string* error);

/// Settings of the play window; filled then passed once.
struct WindowDef {
    std::string title = "Deixis";
    int width = 1280;   // initial client size in screen coordinates
    int height = 720;
    bool vsync = true;  // swap interval 1; the sim runs on its own fixed 60 Hz accumulator either way
    bool resizable = true;
};

/// An SDL2 window with a GL 3.3 core context. Initializes the SDL video subsystem if needed.
/// Returns nullptr and a one-line reason in *error (no display, no GL, ...).
std::unique_ptr<RenderContext> createSdlWindowContext(const WindowDef& def, std::string* error);

}  // namespace deixis::render
