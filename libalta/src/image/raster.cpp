#include "alta/image/raster.h"

#include <algorithm>
#include <stdexcept>

namespace alta::image {

Raster::Raster(int width, int height, Rgba8 fill) : width_(width), height_(height) {
  if (width < 0 || height < 0) throw std::invalid_argument("a raster's size is not negative");
  bytes_.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t k = 0; k < bytes_.size(); k += 4) {
    bytes_[k] = fill.r;
    bytes_[k + 1] = fill.g;
    bytes_[k + 2] = fill.b;
    bytes_[k + 3] = fill.a;
  }
}

Rgba8 Raster::at(int x, int y) const {
  const std::uint8_t* p = &bytes_[(static_cast<std::size_t>(y) * width_ + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Raster::fill_rect(int x, int y, int w, int h, Rgba8 c) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = std::min(x + w, width_), y1 = std::min(y + h, height_);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) put(xx, yy, c);
}

bool Raster::opaque() const {
  for (std::size_t k = 3; k < bytes_.size(); k += 4)
    if (bytes_[k] != 255) return false;
  return true;
}

}  // namespace alta::image
