// A picture in memory: 8-bit sRGB pixels with alpha, the top row first,
// as a PNG image holds them.
//
// The image module draws with it (the data's pixels, a colour bar, its
// numbers) and io's PNG writer encodes it; x counts columns from the left
// and y rows from the top. Drawing outside the raster is clipped, so that
// a label near an edge needs no care from its caller.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace alta::image {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba8&) const = default;
};

class Raster {
 public:
  Raster() = default;
  // width x height pixels of one colour. Throws std::invalid_argument for
  // a negative size.
  Raster(int width, int height, Rgba8 fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  Rgba8 at(int x, int y) const;  // inside the raster
  void set(int x, int y, Rgba8 c) {
    if (x >= 0 && y >= 0 && x < width_ && y < height_) put(x, y, c);
  }
  // The rectangle of w x h pixels whose top-left pixel is (x, y), clipped.
  void fill_rect(int x, int y, int w, int h, Rgba8 c);
  // Whether every pixel has alpha 255.
  bool opaque() const;
  // 4 bytes per pixel (R, G, B, A), row by row from the top.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void put(int x, int y, Rgba8 c) {
    std::uint8_t* p = &bytes_[(static_cast<std::size_t>(y) * width_ + x) * 4];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
  }
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace alta::image
