// The play window: SDL2 with a GL 3.3 core context, vsync, resizable.
#include "render/context.hpp"

#include <SDL2/SDL.h>

namespace deixis::render {
namespace {

void* sdlLoader(const char* name) { return SDL_GL_GetProcAddress(name); }

class SdlWindowContext final : public RenderContext {
public:
    // The video subsystem is deliberately left running until the process exits: quitting it unloads
    // the GL driver, after which LeakSanitizer can no longer attribute the driver's process-lifetime
    // allocations to it, so the sanitizer build would report them as ours (.ci/lsan.supp).
    ~SdlWindowContext() override {
        if (glContext_) SDL_GL_DeleteContext(glContext_);
        if (window_) SDL_DestroyWindow(window_);
    }

    bool open(const WindowDef& def, std::string* error) {
        if (!SDL_WasInit(SDL_INIT_VIDEO) && SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
            return fail(error, "SDL video init failed");
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
        SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
        SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
        Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
        if (def.resizable) flags |= SDL_WINDOW_RESIZABLE;
        window_ = SDL_CreateWindow(def.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                   def.width, def.height, flags);
        if (!window_) return fail(error, "SDL_CreateWindow failed");
        glContext_ = SDL_GL_CreateContext(window_);
        if (!glContext_) return fail(error, "no OpenGL 3.3 core context for the window");
        if (SDL_GL_MakeCurrent(window_, glContext_) != 0) return fail(error, "SDL_GL_MakeCurrent failed");
        // vsync is a wish, not a requirement: a driver without it still plays (the accumulator paces the sim).
        if (def.vsync) SDL_GL_SetSwapInterval(1);
        if (!gl_.load(&sdlLoader, error)) return false;
        const GLubyte* renderer = gl_.GetString(GL_RENDERER);
        renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
        return true;
    }

    int width() const override {
        int w = 0, h = 0;
        SDL_GL_GetDrawableSize(window_, &w, &h);
        return w;
    }
    int height() const override {
        int w = 0, h = 0;
        SDL_GL_GetDrawableSize(window_, &w, &h);
        return h;
    }
    const GlApi& gl() const override { return gl_; }
    void present() override { SDL_GL_SwapWindow(window_); }
    std::string description() const override { return "SDL2 window (" + renderer_ + ")"; }

private:
    static bool fail(std::string* error, const char* what) {
        if (error) *error = std::string(what) + ": " + SDL_GetError();
        return false;
    }

    SDL_Window* window_ = nullptr;
    SDL_GLContext glContext_ = nullptr;
    GlApi gl_;
    std::string renderer_;
};

}  // namespace

std::unique_ptr<RenderContext> createSdlWindowContext(const WindowDef& def, std::string* error) {
    auto context = std::make_unique<SdlWindowContext>();
    if (!context->open(def, error)) return nullptr;
    return context;
}

}  // namespace deixis::render
