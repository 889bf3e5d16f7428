// A 5x7 bitmap font for ASCII 32..126, drawn as data in font.cpp, for the HUD and debug labels.
#pragma once

#include <cstdint>
#include <vector>

namespace deixis::render {

inline constexpr int kGlyphWidth = 5;    // pixels of ink per glyph
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // ink plus one column of spacing
inline constexpr int kLineAdvance = 9;   // ink plus two rows of spacing
inline constexpr int kFirstGlyph = 32;   // ' '
inline constexpr int kLastGlyph = 126;   // '~'
inline constexpr int kGlyphCount = kLastGlyph - kFirstGlyph + 1;

/// Row bits of one glyph, top row first; bit 4 is the leftmost column. Characters outside 32..126
/// give the glyph of '?'.
const std::uint8_t* glyphRows(char c);

/// True when pixel (x, y) of glyph c is ink; x in 0..4 from the left, y in 0..6 from the top.
bool glyphPixel(char c, int x, int y);

/// The whole font as an 8-bit coverage atlas: kGlyphCount cells of kGlyphWidth x kGlyphHeight side by
/// side (width kGlyphCount * kGlyphWidth, height kGlyphHeight), rows top-down, 255 = ink.
std::vector<std::uint8_t> fontAtlas();

}  // namespace deixis::render
