// The one table of OpenGL 3.3 core entry points the renderer calls, loaded from the current context.
#pragma once

#include <GL/glcorearb.h>

#include <string>

namespace deixis::render {

/// Looks up a GL entry point by name in the context that is current (SDL_GL_GetProcAddress,
/// OSMesaGetProcAddress, later eglGetProcAddress). Returns nullptr when the name is unknown.
using GlProcLoader = void* (*)(const char* name);

// X-macro list of every entry point we use: one place to add a function, checked at load time.
// Link-time gl* symbols are never called: on Mesa-only machines both contexts share one dispatch
// table, which would hide the bug; a vendor driver in the window would not (docs/architecture.md, "Rendering").
#define DEIXIS_GL_FUNCTIONS(X)                                                     \
    X(PFNGLGETSTRINGPROC, GetString)                                               \
    X(PFNGLGETERRORPROC, GetError)                                                 \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                           \
    X(PFNGLVIEWPORTPROC, Viewport)                                                 \
    X(PFNGLSCISSORPROC, Scissor)                                                   \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                             \
    X(PFNGLCLEARPROC, Clear)                                                       \
    X(PFNGLENABLEPROC, Enable)                                                     \
    X(PFNGLDISABLEPROC, Disable)                                                   \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                               \
    X(PFNGLFINISHPROC, Finish)                                                     \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                           \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                             \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                             \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                   \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                   \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                             \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                             \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                             \
    X(PFNGLBUFFERDATAPROC, BufferData)                                             \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                       \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                       \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                   \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                           \
    X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                           \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                             \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                           \
    X(PFNGLCREATESHADERPROC, CreateShader)                                         \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                         \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                       \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                           \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                 \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                         \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                       \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                         \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                           \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                         \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                               \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                       \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                             \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                             \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                               \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                               \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                               \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                           \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                           \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                       \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                             \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                       \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)

/// GL 3.3 core entry points of one context. Call as gl.Clear(...). Valid only while that context lives.
struct GlApi {
#define DEIXIS_GL_MEMBER(type, name) type name = nullptr;
    DEIXIS_GL_FUNCTIONS(DEIXIS_GL_MEMBER)
#undef DEIXIS_GL_MEMBER

    /// Fills every entry from the current context. On failure returns false and names the first
    /// missing function in *error (the table is then unusable).
    bool load(GlProcLoader loader, std::string* error);
};

/// "GL_INVALID_ENUM" etc. for a glGetError code, for one-line error messages.
const char* glErrorName(GLenum code);

}  // namespace deixis::render
