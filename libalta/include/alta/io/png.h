// PNG pictures of 2-D datasets: the picture a person looks at, not data to
// read back (OpenEXR images, exr.h, are that).
//
// The writer places the samples of one 2-D dataset on the grid
// sample_grid.h works out (ALTA's layout, the samples' own lattice, or
// their rectilinear grid), one data pixel per grid cell, row 0 at the
// bottom, and draws them as image/picture.h says: a preview of RGB values
// (XYZ values converted to linear sRGB first), or one channel through a
// colour map. The channel is chosen by its number from 1, by its name (R,
// G, B of RGB, X, Y, Z of XYZ, "550nm" of spectral data), or is Y, the
// luminance 0.2126 R + 0.7152 G + 0.0722 B of RGB data (the Y of XYZ
// data); without one, a dataset of one value shows its only channel, RGB
// and XYZ data their luminance in a colour map, and spectral data needs one
// said. Pixels no sample reaches are drawn in the background colour (or
// transparent); they are never an error, while a sample off the grid is.
// Confidence intervals are not drawn.
//
// The file is 8-bit RGB (RGBA when transparent pixels are asked for) with
// an sRGB chunk (and the gAMA and cHRM chunks sRGB implies, for viewers that
// know only those), and text chunks that say what the picture shows:
// Software, Description (a sentence), and alta.parametrization, alta.min,
// alta.max (the grid's rectangle), alta.grid, alta.x0 and alta.x1 (the
// columns' and rows' positions, when the layout's formula does not give
// them), alta.mode, alta.channel, alta.scale and alta.range (the values
// shown from the bottom of the map to its top), alta.exposure (previews),
// alta.pixels (picture pixels per data pixel), alta.data (the data's
// rectangle in the picture: left, top, width, height), alta.background,
// alta.outputKind, alta.units, alta.metadata (KEY value lines) and
// alta.history (one command a line). ASCII text is tEXt, other text iTXt
// (UTF-8, invalid bytes replaced by U+FFFD). No time is recorded: the same
// input makes the same bytes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "alta/image/color_map.h"
#include "alta/image/picture.h"
#include "alta/image/raster.h"
#include "alta/io/image_layout.h"
#include "alta/param/parametrization.h"
#include "alta/stream/header.h"
#include "alta/stream/sink.h"

namespace alta::io {

struct PngWriteOptions {
  // A colour map of one channel; by default RGB and XYZ data are a
  // preview, other data viridis.
  std::optional<image::ColorMap> color_map;
  // The channel of a colour map (see above); "" for the default.
  std::string channel;
  bool log = false;
  double exposure = 0;
  std::optional<double> min, max, decades;
  int scale = 0;  // 0: automatic (picture.h)
  std::optional<bool> color_bar;
  image::Rgba8 background{128, 128, 128, 255};
  bool transparent = false;
  // What UNKNOWN_INPUT data is; must agree with data in a parametrization.
  std::optional<param::Parametrization> parametrization;

  // Throws UsageError naming the field of a setting that is not valid
  // whatever the data (those that depend on it are checked by begin()).
  void validate() const;
};

struct PngWriteSummary {
  ImageLayout layout;  // of the data's grid
  std::string grid;    // which grid (describe_grid)
  std::size_t samples = 0;
  std::size_t empty = 0;  // grid pixels without a sample
  std::size_t moved = 0;  // samples within tolerance of their column's or row's position
  std::string mode;       // "preview" or the colour map's name
  std::string channel;    // what is shown: "R, G, B", "Y = 0.2126 R + ...", "G"
  image::Scale scale;     // the values from the bottom of the map to its top
  int scale_factor = 1;
  bool color_bar = false;
  int width = 0, height = 0;  // the picture's
  // Values clamped below the scale's bottom (among them those not
  // positive on a log scale) and above its top.
  std::size_t below = 0, not_positive = 0, above = 0;
};

// Writes one 2-D dataset as a PNG picture on fd. finish() makes the file
// in memory; write() writes it, once the tool's input has ended as a
// stream must (its closing frame read), so that a failure upstream never
// leaves a whole picture downstream. Throws DataError for data a picture
// cannot show (not 2-D, a second dataset, no sample, samples off the grid
// or two on one pixel, a channel the data does not have, a scale the
// values leave without ends), naming the sample or the setting, and
// UsageError for settings the data's mode refuses (picture.h).
class PngWriter : public stream::SampleSink {
 public:
  PngWriter(int fd, std::string name = "stdout", PngWriteOptions options = {});
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;
  // Writes the file finish() made. Throws DataError when it made none.
  void write();
  const PngWriteSummary& summary() const { return summary_; }

 private:
  int fd_;
  std::string name_;
  PngWriteOptions options_;
  image::PictureOptions picture_;
  stream::Header header_;
  // Which values a sample gives the picture: one channel, three (RGB), or
  // a combination (Y of RGB, RGB of XYZ).
  enum class Source { kChannel, kRgb, kRgbLuminance, kXyzToRgb };
  Source source_ = Source::kChannel;
  int channel_ = 0;
  std::vector<double> coords_;  // 2 per sample
  std::vector<double> values_;  // 1 or 3 per sample, as the picture takes them
  std::string file_;
  bool made_ = false;
  PngWriteSummary summary_;
  int datasets_ = 0;
};

// One text chunk: a keyword of 1 to 79 printable Latin-1 characters, and
// its text.
struct PngText {
  std::string key, text;
};

// A raster as a PNG file: 8-bit RGB, or RGBA when some pixel is not
// opaque, with the sRGB chunk and the text chunks given. Throws
// std::invalid_argument for an empty raster or a keyword PNG refuses.
std::string encode_png(const image::Raster& raster, const std::vector<PngText>& text);

}  // namespace alta::io
