// ExrWriter: a 2-D dataset as an OpenEXR image (alta/io/exr.h).
#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>
#include <half.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <type_traits>

#include "alta/error.h"
#include "alta/io/exr.h"
#include "alta/io/fd_writer.h"
#include "alta/io/number_format.h"
#include "alta/io/sample_grid.h"
#include "alta/stream/sample_check.h"
#include "io/exr_common.h"

namespace alta::io {
namespace {

std::string at(const double* x) {
  return "(at " + format_double(x[0]) + ", " + format_double(x[1]) + ")";
}

std::string sample_name(std::size_t index, const double* x) {
  return "sample " + std::to_string(index + 1) + " " + at(x);
}

std::string size_name(const ImageLayout& l) {
  return std::to_string(l.width) + " x " + std::to_string(l.height);
}

// The channels of a dataset's values, in value order.
std::vector<std::string> channel_names(const stream::Header& h) {
  using K = param::OutputKind;
  std::vector<std::string> names;
  if ((h.output_kind == K::kRgb || h.output_kind == K::kXyz || h.output_kind == K::kUnspecified) &&
      h.dim_out == 3) {
    names = {"R", "G", "B"};
  } else if ((h.output_kind == K::kLuminance || h.output_kind == K::kUnspecified) &&
             h.dim_out == 1) {
    names = {"Y"};
  } else if (h.output_kind == K::kSpectral) {
    std::set<std::string> seen;
    for (double w : h.wavelengths) {
      if (!(w > 0) || !std::isfinite(w))
        throw DataError(
            "an OpenEXR spectral channel names a positive wavelength, and the data's "
            "wavelengths include " +
            format_double(w) + " nm");
      names.push_back(exr::spectral_channel_name(w));
      if (!seen.insert(names.back()).second)
        throw DataError("the data names the wavelength " + format_double(w) +
                        " nm twice, and an OpenEXR image has one channel of each name");
    }
  } else {
    for (int c = 0; c < h.dim_out; ++c) names.push_back("V" + std::to_string(c));
  }
  return names;
}

}  // namespace

void ExrWriteOptions::validate() const {
  if (exr::compression_by_name(compression) < 0) {
    std::string names;
    for (auto n : exr_compressions()) names += (names.empty() ? "" : ", ") + std::string(n);
    throw UsageError("unknown compression " + in_quotes(compression) + " (" + field("compression") +
                     "): OpenEXR's are " + names);
  }
  if (fill) {
    if (!std::isfinite(*fill))
      throw UsageError("the fill value (" + field("fill") + ") must be a finite number, not " +
                       format_double(*fill));
    const float f = static_cast<float>(*fill);
    if (!std::isfinite(f) || (!float_pixels && Imath::half(f).isInfinity()))
      throw UsageError("the fill value " + format_double(*fill) + " (" + field("fill") +
                       ") is beyond the range of " +
                       (float_pixels ? std::string("32-bit pixels")
                                     : "16-bit pixels, 65504 (" + field("float_pixels") +
                                           " writes 32-bit ones)"));
  }
  if (parametrization && !has_image_layout(*parametrization))
    throw UsageError("an image's parametrization has 2 coordinates, and " +
                     std::string(param::name(*parametrization)) + " (" + field("parametrization") +
                     ") has " + std::to_string(param::dimension(*parametrization)));
}

std::vector<std::string_view> exr_compressions() {
  return {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
}

bool exr_compression_is_lossy(std::string_view name, bool float_pixels) {
  // pxr24 rounds floats to 24 bits and keeps halves; b44 packs halves
  // only; dwaa and dwab quantize both.
  if (name == "pxr24") return float_pixels;
  if (name == "b44" || name == "b44a") return !float_pixels;
  return name == "dwaa" || name == "dwab";
}

ExrWriter::ExrWriter(int fd, std::string name, ExrWriteOptions options)
    : fd_(fd), name_(std::move(name)), options_(std::move(options)) {
  options_.validate();
}
ExrWriter::~ExrWriter() = default;

void ExrWriter::begin(const stream::Header& h) {
  if (++datasets_ > 1)
    throw DataError("the stream holds more than one dataset, and an OpenEXR image holds one");
  header_ = h;
  header_.parametrization =
      image_parametrization(h, options_.parametrization, "an OpenEXR image holds");
  if (h.has_bounds()) {
    if (!options_.drop_bounds)
      throw DataError(
          "the data carries confidence intervals, which an OpenEXR image cannot "
          "hold: " +
          field("drop_bounds") + " writes the values without them");
    summary_.bounds_dropped = true;
    header_.confidence = stream::Confidence::kNone;
  }
  channel_names(header_);  // refuses what no channel can name, before any sample
  if (h.sample_count && *h.sample_count <= kMaxExrPixels) {
    coords_.reserve(2 * *h.sample_count);
    values_.reserve(*h.sample_count * static_cast<std::size_t>(h.dim_out));
  }
}

void ExrWriter::append(const stream::SampleView& v) {
  stream::check_samples(v, summary_.samples, "cannot write an OpenEXR image", "OpenEXR images");
  if (summary_.samples + v.count > kMaxExrPixels)
    throw DataError("the data holds more than " + std::to_string(kMaxExrPixels) +
                    " samples, the most pixels of an image alta writes");
  coords_.insert(coords_.end(), v.inputs.begin(), v.inputs.end());
  const std::size_t dout = static_cast<std::size_t>(v.dim_out);
  for (std::size_t s = 0; s < v.count; ++s)
    for (std::size_t c = 0; c < dout; ++c) {
      const double x = v.values[s * dout + c];
      const float f = static_cast<float>(x);
      const bool too_large =
          !std::isfinite(f) || (!options_.float_pixels && Imath::half(f).isInfinity());
      if (too_large)
        throw DataError(
            "cannot write an OpenEXR image: " + sample_name(summary_.samples + s, v.input(s)) +
            ": its value in channel " + std::to_string(c + 1) + ", " + format_double(x) +
            ", is beyond the range of " +
            (options_.float_pixels
                 ? std::string("32-bit pixels")
                 : "16-bit pixels, 65504: " + field("float_pixels") + " writes 32-bit ones"));
      values_.push_back(f);
    }
  summary_.samples += v.count;
}

void ExrWriter::finish() {
  const std::size_t n = summary_.samples;
  if (n == 0) throw DataError("the dataset holds no sample, and an image needs at least one");
  const param::Parametrization p = header_.parametrization;
  const SampleGrid grid = place_on_grid(p, coords_, "cannot write an OpenEXR image");
  std::vector<double>().swap(coords_);
  const ImageLayout& layout = grid.layout;
  summary_.layout = layout;
  summary_.alta_layout = grid.kind == GridKind::kAltaLayout;
  summary_.grid = describe_grid(grid);
  summary_.moved = grid.moved;
  summary_.axes_recorded = grid.axes_recorded;
  const int W = layout.width, H = layout.height;
  const auto& owner = grid.owner;
  const auto& column = grid.columns;
  const auto& row = grid.rows;

  // Pixels no sample reached: refused, or given the fill value.
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      if (owner[static_cast<std::size_t>(j) * W + i]) continue;
      if (!options_.fill) {
        const double x[2] = {column[i], row[j]};
        std::string outside;
        if (!in_parametrization_range(p, {x[0], x[1]}))
          outside = "; it is outside " + std::string(param::name(p)) + "'s range (" +
                    describe_parametrization_range(p) + "), whose pixels readers drop";
        throw DataError("cannot write an OpenEXR image: pixel (" + std::to_string(i) + ", " +
                        std::to_string(j) + ") " + at(x) + " of the " + size_name(layout) +
                        " image (" + summary_.grid + ") has no sample" + outside + "; " +
                        field("fill") + " gives such pixels a value");
      }
      ++summary_.filled;
    }

  // The pixels, top row first, then the alpha channel when some are filled,
  // in the pixel type of the file: OpenEXR writes a channel from a slice of
  // its own type only.
  const std::vector<std::string> names = channel_names(header_);
  const std::size_t dout = names.size();
  const std::size_t stride = dout + (summary_.filled ? 1 : 0);
  const std::size_t cells = static_cast<std::size_t>(W) * H * stride;
  std::unique_ptr<float[]> floats;
  std::unique_ptr<Imath::half[]> halves;  // a trivial type: not zeroed
  const auto fill_pixels = [&](auto* out) {
    using T = std::remove_pointer_t<decltype(out)>;
    const T fill = static_cast<T>(static_cast<float>(options_.fill.value_or(0)));
    for (int j = 0; j < H; ++j) {
      T* out_row = out + static_cast<std::size_t>(H - 1 - j) * W * stride;
      for (int i = 0; i < W; ++i) {
        T* px = out_row + static_cast<std::size_t>(i) * stride;
        const std::uint32_t o = owner[static_cast<std::size_t>(j) * W + i];
        if (o) {
          const float* v = &values_[(o - 1) * dout];
          for (std::size_t c = 0; c < dout; ++c) px[c] = static_cast<T>(v[c]);
        } else {
          std::fill_n(px, dout, fill);
        }
        if (summary_.filled) px[dout] = static_cast<T>(o ? 1.0f : 0.0f);
      }
    }
  };
  if (options_.float_pixels) {
    floats = std::make_unique_for_overwrite<float[]>(cells);
    fill_pixels(floats.get());
  } else {
    halves = std::make_unique_for_overwrite<Imath::half[]>(cells);
    fill_pixels(halves.get());
  }
  std::vector<float>().swap(values_);

  Imf::Header hdr(W, H);
  hdr.compression() = static_cast<Imf::Compression>(exr::compression_by_name(options_.compression));
  const Imf::PixelType type = options_.float_pixels ? Imf::FLOAT : Imf::HALF;
  char* base = options_.float_pixels ? reinterpret_cast<char*>(floats.get())
                                     : reinterpret_cast<char*>(halves.get());
  const std::size_t bytes = options_.float_pixels ? sizeof(float) : sizeof(Imath::half);
  Imf::FrameBuffer fb;
  const std::size_t xs = stride * bytes, ys = xs * W;
  auto add_channel = [&](const std::string& name, std::size_t k) {
    hdr.channels().insert(name, Imf::Channel(type));
    fb.insert(name, Imf::Slice(type, base + k * bytes, xs, ys));
  };
  for (std::size_t c = 0; c < dout; ++c) add_channel(names[c], c);
  if (summary_.filled) {
    add_channel(exr::kCoverageChannel, dout);
    hdr.insert(exr::kFill, Imf::DoubleAttribute(*options_.fill));
  }
  if (header_.output_kind == param::OutputKind::kXyz)
    Imf::addChromaticities(hdr,
                           Imf::Chromaticities(Imath::V2f(1, 0), Imath::V2f(0, 1), Imath::V2f(0, 0),
                                               Imath::V2f(1.0f / 3, 1.0f / 3)));
  hdr.insert(exr::kVersion, Imf::IntAttribute(exr::kImageVersion));
  hdr.insert(exr::kParametrization, Imf::StringAttribute(std::string(param::name(p))));
  hdr.insert(exr::kMin, Imf::V2dAttribute(Imath::V2d(layout.min[0], layout.min[1])));
  hdr.insert(exr::kMax, Imf::V2dAttribute(Imath::V2d(layout.max[0], layout.max[1])));
  if (summary_.axes_recorded) {
    hdr.insert(exr::kColumns, Imf::StringAttribute(exr::format_numbers(column)));
    hdr.insert(exr::kRows, Imf::StringAttribute(exr::format_numbers(row)));
  }
  hdr.insert(exr::kOutputKind, Imf::StringAttribute(std::string(param::name(header_.output_kind))));
  hdr.insert(exr::kUnits, Imf::StringAttribute(std::string(param::name(header_.units))));
  hdr.insert(exr::kChannels, Imf::StringVectorAttribute(names));
  Imf::StringVector metadata;
  for (const auto& m : header_.metadata) {
    metadata.push_back(m.key);
    metadata.push_back(m.value);
  }
  hdr.insert(exr::kMetadata, Imf::StringVectorAttribute(metadata));
  hdr.insert(exr::kHistory, Imf::StringVectorAttribute(header_.history));

  exr::MemoryOStream image;
  try {
    // The offset table is written when the file object is destroyed.
    Imf::OutputFile file(image, hdr, 0);
    file.setFrameBuffer(fb);
    file.writePixels(H);
  } catch (const std::exception& e) {
    throw Error(ExitCode::kInternal,
                std::string("internal: OpenEXR refused the image alta made: ") + e.what());
  }
  image_ = image.release();
  made_ = true;
}

void ExrWriter::write() {
  if (!made_) throw DataError("no dataset was given to make an OpenEXR image of");
  FdWriter out(fd_, name_);
  out.write(image_);
  out.flush();
}

}  // namespace alta::io
