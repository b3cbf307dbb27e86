// OpenEXR images of 2-D datasets: one pixel per sample of a regular grid.
//
// The writer places each sample of a 2-D dataset in a pixel of the grid
// sample_grid.h works out from the samples: ALTA's layout of the
// parametrization when the samples fit it, otherwise their own regular
// lattice, otherwise their rectilinear grid (MERL's theta_h bins), whose
// column and row positions the image records.
// Channels are R, G, B for RGB (and XYZ, with the chromaticities OpenEXR
// prescribes for it), Y for one value, and one channel per wavelength for
// spectral data, named as Fichet, Pacanowski and Wilkie's "An OpenEXR Layout
// for Spectral Images" (JCGT 10(3), 2021) names reflective spectra:
// "T.<wavelength>nm", the decimal separator a comma ("T.550nm",
// "T.412,5nm"). Other values are channels V0, V1, ... Everything else the
// stream says goes into header attributes named "alta.*" (parametrization,
// ranges, output kind, units, channel order, metadata, history), so that
// alta reads its own images back exactly: the same positions, header and,
// with 32-bit pixels, the values rounded once to float.
//
// The reader reads alta's images by those attributes, and any other
// single-part flat image (scan lines or tiles) as a slice in ALTA's layout
// of a parametrization it is told (STARK_2D by default, like ALTA's plugin),
// at the file's own size. Pixels outside the parametrization's range are
// dropped unless asked for. Files are bounded (kMaxExrFileBytes), and their
// headers are checked against their size before OpenEXR reads a pixel, so
// that what a header claims costs nothing the file does not hold.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "alta/io/image_layout.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::io {

// The largest file the reader takes (a pipe is read into memory).
inline constexpr std::size_t kMaxExrFileBytes = std::size_t{1} << 30;
// The largest image, either way: columns, rows and pixels.
inline constexpr int kMaxExrSide = 1 << 16;
inline constexpr std::uint64_t kMaxExrPixels = std::uint64_t{1} << 24;

// OpenEXR's compressions by their names ("none", "rle", "zips", "zip",
// "piz", "pxr24", "b44", "b44a", "dwaa", "dwab").
std::vector<std::string_view> exr_compressions();
// Whether a compression loses information: pxr24 on 32-bit pixels, b44
// and b44a on 16-bit ones, dwaa and dwab on both.
bool exr_compression_is_lossy(std::string_view name, bool float_pixels);

struct ExrWriteOptions {
  bool float_pixels = false;  // 32-bit pixels; 16-bit (half) otherwise, as ALTA writes
  std::string compression = "zip";
  std::optional<double> fill;  // the value of pixels no sample reaches
  // What UNKNOWN_INPUT data is; must agree with data in a parametrization.
  std::optional<param::Parametrization> parametrization;
  bool drop_bounds = false;  // write data with confidence intervals without them

  // Throws UsageError naming the field of a setting that is not valid.
  void validate() const;
};

struct ExrWriteSummary {
  ImageLayout layout;
  bool alta_layout = false;  // ALTA's layout of the parametrization
  std::string grid;          // which grid, for messages (describe_grid)
  std::size_t samples = 0;
  std::size_t filled = 0;  // pixels given the fill value
  // Samples within tolerance of their pixel's column (or row) position,
  // not on it to the bit: the image records one position per column.
  std::size_t moved = 0;
  bool axes_recorded = false;  // positions recorded value by value
  bool bounds_dropped = false;
};

// Writes one 2-D dataset as an OpenEXR image on fd. finish() makes the
// image, in memory (OpenEXR seeks back in what it writes, which a pipe
// cannot); write() then writes it on fd. A tool calls write() once its
// input has ended as a stream must (its closing frame read), so that an
// upstream failure after the dataset's end never leaves a whole image
// downstream. Throws DataError for data an image cannot hold (not 2-D, a
// second dataset, samples off the grid or on one pixel, pixels no sample
// reaches without a fill value, bounds unless dropped, values beyond
// half's range in 16-bit pixels), naming the sample or the pixel.
class ExrWriter : public stream::SampleSink {
 public:
  ExrWriter(int fd, std::string name = "stdout", ExrWriteOptions options = {});
  ~ExrWriter() override;
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;
  // Writes the image finish() made. Throws DataError when it made none.
  void write();
  const ExrWriteSummary& summary() const { return summary_; }

 private:
  int fd_;
  std::string name_;
  ExrWriteOptions options_;
  stream::Header header_;
  std::vector<double> coords_;  // 2 per sample, as given
  std::vector<float> values_;   // dim_out per sample, rounded once
  std::string image_;           // the file, once finish() made it
  bool made_ = false;
  ExrWriteSummary summary_;
  int datasets_ = 0;
};

struct ExrReadOptions {
  // The parametrization of an image alta did not write, in ALTA's layout
  // at the image's size; and, optionally, its ranges instead of ALTA's.
  std::optional<param::Parametrization> parametrization;
  std::optional<std::array<double, 2>> min, max;
  bool keep_invalid = false;  // keep pixels outside the parametrization's range
};

struct ExrReadSummary {
  ImageLayout layout;
  bool alta_image = false;  // written by alta (its attributes)
  std::string channels;     // the channels read, "R, G, B"
  std::size_t pixels = 0;
  std::size_t kept = 0;
  std::size_t dropped_invalid = 0;  // outside the parametrization's range
  std::size_t dropped_filled = 0;   // pixels alta's writer filled (alpha 0)
};

// Reads an OpenEXR image (path "-" for stdin) as one 2-D dataset into sink,
// row 0 (the image's bottom) first. Throws DataError, in alta's words, for
// files that are not OpenEXR images, corrupt or truncated ones, deep and
// multi-part files, images without channels alta reads, pixels that are
// not finite, and files beyond the limits above; UsageError for options
// that do not apply to the image.
ExrReadSummary read_exr(const std::string& path, stream::SampleSink& sink,
                        const ExrReadOptions& options = {});

}  // namespace alta::io
