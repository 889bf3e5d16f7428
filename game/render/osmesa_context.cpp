// Headless GL: an OSMesa core-profile context rendering into a pixel buffer we own.
#include "render/context.hpp"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace deixis::render {
namespace {

void* osmesaLoader(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public RenderContext {
public:
    OsmesaContext(OSMesaContext ctx, int w, int h) : ctx_(ctx), width_(w), height_(h) {
        pixels_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    }
    ~OsmesaContext() override {
        if (ctx_) OSMesaDestroyContext(ctx_);
    }

    bool makeCurrent(std::string* error) {
        if (!OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
            if (error) *error = "OSMesaMakeCurrent failed";
            return false;
        }
        if (!gl_.load(&osmesaLoader, error)) return false;
        // A NULL renderer string is the symptom of libGL linked into an OSMesa program (docs/architecture.md, "Rendering").
        const GLubyte* renderer = gl_.GetString(GL_RENDERER);
        if (!renderer) {
            if (error) *error = "OSMesa context has no GL_RENDERER (is libGL linked in?)";
            return false;
        }
        renderer_ = reinterpret_cast<const char*>(renderer);
        return true;
    }

    int width() const override { return width_; }
    int height() const override { return height_; }
    const GlApi& gl() const override { return gl_; }
    void present() override { gl_.Finish(); }  // the buffer is only written on glFinish
    std::string description() const override { return "OSMesa offscreen (" + renderer_ + ")"; }

private:
    OSMesaContext ctx_ = nullptr;
    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint32_t> pixels_;  // RGBA8, rows bottom-up, as glReadPixels returns them
    GlApi gl_;
    std::string renderer_;
};

}  // namespace

std::unique_ptr<RenderContext> createOsmesaContext(int width, int height, std::string* error) {
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
        if (error) *error = "offscreen size must be 1..8192 pixels per side";
        return nullptr;
    }
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        if (error) *error = "OSMesaCreateContextAttribs could not create a GL 3.3 core context";
        return nullptr;
    }
    auto context = std::make_unique<OsmesaContext>(ctx, width, height);
    if (!context->makeCurrent(error)) return nullptr;
    return context;
}

}  // namespace deixis::render
