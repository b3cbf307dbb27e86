// A 2-D dataset's values as a picture a person looks at: a preview of
// RGB values, or one channel through a colour map, with a colour bar.
//
// The values are one per pixel of the data's grid (row 0 at the bottom, as
// image_layout.h lays a 2-D dataset out), NaN where no sample is. Each
// value is placed on a Scale (tone_map.h):
//
// - a preview (3 channels, linear RGB): each channel's value times
//   2^exposure, positioned on the scale, is the light of that channel, then
//   encoded by sRGB's transfer function. The scale is [0, 1] unless min
//   or max say otherwise: the values clamped at 1 (white);
// - a colour map (1 channel): the value's position on the scale is the
//   position in the map. The scale is the data's range, from its least to
//   its largest value; for a diverging map, symmetric about 0: [-m, m] with
//   m the largest |value| (or [-max, max], [min, -min] when one end is
//   given), so that 0 is the map's neutral middle.
//
// With log, the scale is logarithmic, for the dynamic range of specular
// peaks: its top is max, or the largest value; its bottom is min, or the
// larger of the least positive value and the top / 10^decades (3 decades
// unless said). A value at or below 0 is at the bottom. Values beyond
// either end are clamped to it. A logarithmic preview places each pixel's
// luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (times 2^exposure; its
// values are those of the scale's default ends) at t on the scale and
// multiplies its three channels by t / Y: the pixel keeps its colour, its
// luminance becomes t, and a channel beyond 1 is clamped.
//
// Each pixel of the data is scale x scale pixels of the picture (nearest,
// so that a 90 x 90 slice is as sharp at 360 x 360); pixels without a
// sample are the background colour, or transparent. The colour bar stands
// at the right of the data, as tall as it (or taller, for the labels of
// a small one), from the scale's bottom to its top, with the ticks of
// ticks.h; the bar of a preview is the grey of each position. Without a
// colour bar the picture is the data's pixels only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "alta/image/color_map.h"
#include "alta/image/raster.h"
#include "alta/image/tone_map.h"

namespace alta::image {

// The largest picture made: pixels along a side, and in all.
inline constexpr int kMaxPictureSide = 1 << 15;
inline constexpr std::uint64_t kMaxPicturePixels = std::uint64_t{1} << 26;
// The side a scale of 0 (automatic) makes the data's longer side reach, at
// least, with whole pixels per data pixel.
inline constexpr int kAutoScaleSide = 256;

struct ValueImage {
  int width = 0;     // columns: the first coordinate
  int height = 0;    // rows: the second coordinate, row 0 at the bottom
  int channels = 1;  // 1 for a colour map, 3 (linear R, G, B) for a preview
  // (j * width + i) * channels + c for pixel (i, j), channel c; finite, or
  // NaN in every channel of a pixel that no sample reaches.
  std::vector<double> values;
};

enum class PictureMode { kPreview, kColorMap };

struct PictureOptions {
  PictureMode mode = PictureMode::kPreview;
  ColorMap color_map = ColorMap::kViridis;
  bool log = false;
  double exposure = 0;                   // stops: a preview's values times 2^exposure
  std::optional<double> min, max;        // the scale's ends (defaults above)
  std::optional<double> decades;         // a log scale's depth below its top (3)
  int scale = 0;                         // picture pixels per data pixel along a side; 0: automatic
  std::optional<bool> color_bar;         // on for colour maps, off for previews, unless said
  Rgba8 background{128, 128, 128, 255};  // of the margins and the pixels without a sample
  bool transparent = false;              // pixels without a sample get alpha 0

  // Throws UsageError naming the field of a setting that is not valid or
  // does not apply to the mode (exposure for a colour map, log for a
  // diverging map, decades without log or with min), or min not below max.
  void validate() const;
  bool wants_color_bar() const { return color_bar.value_or(mode == PictureMode::kColorMap); }
};

struct Picture {
  Raster raster;
  Scale scale;           // the range of values shown, from the bar's bottom to its top
  int scale_factor = 1;  // picture pixels per data pixel along a side
  bool color_bar = false;
  int data_x = 0, data_y = 0;  // the top-left pixel of the data's top row in the raster
  std::size_t empty = 0;       // data pixels without a sample
  // Values (channel values of a preview, luminances of a log preview)
  // below the scale's bottom, among them those at or below 0 on a log
  // scale, and above its top: clamped.
  std::size_t below = 0, not_positive = 0, above = 0;
};

// Throws UsageError for invalid options, DataError when the data leaves
// the scale without ends (a log scale and no positive value, an empty
// image, min above the largest value) or the picture would be larger than
// kMaxPictureSide or kMaxPicturePixels, naming the fields to change.
Picture render_picture(const ValueImage& image, const PictureOptions& options);

}  // namespace alta::image
