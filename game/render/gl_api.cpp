// Loads the GL 3.3 core function table from whichever context is current.
#include "render/gl_api.hpp"

namespace deixis::render {

bool GlApi::load(GlProcLoader loader, std::string* error) {
    if (!loader) {
        if (error) *error = "no GL loader (no current context)";
        return false;
    }
    // Object pointer -> function pointer goes through memcpy-free reinterpret_cast: POSIX guarantees
    // both have the same representation (dlsym relies on it too).
#define DEIXIS_GL_LOAD(type, name)                                                  \
    name = reinterpret_cast<type>(loader("gl" #name));                              \
    if (!name) {                                                                    \
        if (error) *error = "OpenGL function gl" #name " is not available";        \
        return false;                                                               \
    }
    DEIXIS_GL_FUNCTIONS(DEIXIS_GL_LOAD)
#undef DEIXIS_GL_LOAD
    return true;
}

const char* glErrorName(GLenum code) {
    switch (code) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "unknown GL error";
    }
}

}  // namespace deixis::render
