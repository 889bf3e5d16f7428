// Screenshots: read the frame back from GL, store it top-down, write it as PNG.
#pragma once

#include "render/gl_api.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace deixis::render {

/// An RGBA8 picture, rows top-down (row 0 is the top of the screen), as image files store them.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

    /// Pixel at column x, row y (y = 0 at the top); {0,0,0,0} outside the image.
    struct Rgba {
        std::uint8_t r, g, b, a;
    };
    Rgba at(int x, int y) const;
};

/// Reads width x height pixels of the current framebuffer (call after drawing; in a window before
/// present()), waits for the GPU, and flips GL's bottom-up rows into an Image.
Image readFramebuffer(const GlApi& gl, int width, int height);

/// Writes an Image as PNG, creating missing parent directories. Returns false with a one-line
/// reason in *error ("out/x.png: cannot write ...") on failure.
bool writePng(const std::string& path, const Image& image, std::string* error);

}  // namespace deixis::render
