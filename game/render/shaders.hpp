// The renderer's GLSL sources, embedded at build time from game/render/shaders/ (cmake/EmbedText.cmake).
#pragma once

namespace deixis::render::shaders {

extern const char* const kQuadVert;  // quad.vert: instanced quads (tiles, entities, glyphs)
extern const char* const kQuadFrag;  // quad.frag: every shape, compiled once per GROUP (no #version line)
extern const char* const kLineVert;  // line.vert: debug lines
extern const char* const kLineFrag;  // line.frag

}  // namespace deixis::render::shaders
