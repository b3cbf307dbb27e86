// A bitmap font of the characters numbers are written with, for the
// labels of a colour bar: 0-9, '.', '-', '+', 'e' and the space.
//
// Each glyph is 5 x 7 pixels on an advance of 6, drawn at an integer scale
// (each pixel a square of scale x scale), so that labels stay sharp at
// every size of picture and need no font file.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "alta/image/raster.h"

namespace alta::image {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // the glyph and a column of space

// The rows of c's glyph, top first, bit 4 the leftmost pixel; nullopt for
// a character the font does not have.
std::optional<std::array<std::uint8_t, kGlyphHeight>> glyph(char c);
// Whether every character of text has a glyph.
bool can_draw(std::string_view text);
// The width in pixels of text drawn at scale (no space after the last
// glyph), 0 for no text.
int text_width(std::string_view text, int scale);
// Draws text with its top-left corner at (x, y), clipped to the raster.
// Throws std::invalid_argument for a character without a glyph.
void draw_text(Raster& raster, int x, int y, std::string_view text, Rgba8 color, int scale);

}  // namespace alta::image
