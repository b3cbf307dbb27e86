#include "alta/image/font.h"

#include <stdexcept>
#include <string>

namespace alta::image {
namespace {

using Rows = std::array<std::uint8_t, kGlyphHeight>;

struct Entry {
  char c;
  Rows rows;
};

// Drawn for this font: each row's five bits, the leftmost bit 4 (0x10).
constexpr Entry kGlyphs[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
};

}  // namespace

std::optional<Rows> glyph(char c) {
  for (const Entry& e : kGlyphs)
    if (e.c == c) return e.rows;
  return std::nullopt;
}

bool can_draw(std::string_view text) {
  for (char c : text)
    if (!glyph(c)) return false;
  return true;
}

int text_width(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - (kGlyphAdvance - kGlyphWidth)) * scale;
}

void draw_text(Raster& raster, int x, int y, std::string_view text, Rgba8 color, int scale) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto rows = glyph(text[k]);
    if (!rows)
      throw std::invalid_argument("the font has no glyph for '" + std::string(1, text[k]) + "'");
    const int left = x + static_cast<int>(k) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphHeight; ++r)
      for (int c = 0; c < kGlyphWidth; ++c)
        if ((*rows)[r] & (0x10 >> c))
          raster.fill_rect(left + c * scale, y + r * scale, scale, scale, color);
  }
}

}  // namespace alta::image
