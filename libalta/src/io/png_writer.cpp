// PngWriter and encode_png: a 2-D dataset as a PNG picture (alta/io/png.h).
#include <png.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "alta/error.h"
#include "alta/io/fd_writer.h"
#include "alta/io/number_format.h"
#include "alta/io/png.h"
#include "alta/io/sample_grid.h"
#include "alta/stream/sample_check.h"
#include "alta/version.h"
#include "util/text.h"

namespace alta::io {
namespace {

constexpr const char* kContext = "cannot write a PNG image";
constexpr const char* kLuminance = "Y = 0.2126 R + 0.7152 G + 0.0722 B";

// IEC 61966-2-1's matrix from CIE XYZ (D65) to linear sRGB.
constexpr std::array<std::array<double, 3>, 3> kXyzToRgb = {
    {{3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}}};

using K = param::OutputKind;

bool is_rgb(const stream::Header& h) {
  return (h.output_kind == K::kRgb || h.output_kind == K::kUnspecified) && h.dim_out == 3;
}
bool is_xyz(const stream::Header& h) { return h.output_kind == K::kXyz && h.dim_out == 3; }

// The name of value c of a sample, as messages and the picture's text say it.
std::string channel_name(const stream::Header& h, int c) {
  if (is_rgb(h)) return std::string(1, "RGB"[c]);
  if (is_xyz(h)) return std::string(1, "XYZ"[c]);
  if (h.output_kind == K::kLuminance && h.dim_out == 1) return "Y";
  if (h.output_kind == K::kSpectral && c < static_cast<int>(h.wavelengths.size()))
    return format_double(h.wavelengths[static_cast<std::size_t>(c)]) + "nm";
  return h.dim_out == 1 ? std::string("the value") : "value " + std::to_string(c + 1);
}

// "R, G, B", "550nm, ..., 700nm": what the data offers, for messages.
std::string channel_list(const stream::Header& h) {
  const int n = h.dim_out;
  if (n > 4)
    return channel_name(h, 0) + ", " + channel_name(h, 1) + ", ..., " + channel_name(h, n - 1);
  std::string s;
  for (int c = 0; c < n; ++c) s += (c ? ", " : "") + channel_name(h, c);
  return s;
}

// A channel as the option names it: a number from 1, a letter, or
// "<wavelength>nm". nullopt when it is none of these forms.
struct ChannelSpec {
  int number = 0;         // from 1, or 0
  char letter = 0;        // R, G, B, X, Y, Z, or 0
  double nanometres = 0;  // or 0
};

std::optional<ChannelSpec> parse_channel(const std::string& s) {
  if (s.size() == 1 && std::string_view("RGBXYZ").find(s[0]) != std::string_view::npos)
    return ChannelSpec{0, s[0], 0};
  const char* b = s.c_str();
  char* end = nullptr;
  if (!s.empty() && s.find_first_not_of("0123456789") == std::string::npos) {
    const long n = std::strtol(b, &end, 10);
    if (n >= 1 && n <= 1 << 20) return ChannelSpec{static_cast<int>(n), 0, 0};
    return std::nullopt;
  }
  if (s.size() > 2 && s.ends_with("nm")) {
    const double w = std::strtod(b, &end);
    if (end == b + s.size() - 2 && w > 0 && std::isfinite(w)) return ChannelSpec{0, 0, w};
  }
  return std::nullopt;
}

std::string pixel_text(image::Rgba8 c) {
  return std::to_string(c.r) + " " + std::to_string(c.g) + " " + std::to_string(c.b);
}

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + format_double(x);
  return s;
}

// Text as a PNG keeps it: ASCII as it is (tEXt); anything else as UTF-8,
// each byte that is not part of a well-formed sequence, and NUL, replaced
// by U+FFFD (iTXt).
struct ChunkText {
  bool ascii = true;
  std::string text;
};

ChunkText chunk_text(const std::string& s) {
  ChunkText t;
  for (unsigned char c : s)
    if (c == 0 || c >= 0x80) t.ascii = false;
  if (t.ascii) {
    t.text = s;
    return t;
  }
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = s[i] == 0 ? 0 : util::utf8_length(s, i);
    if (n == 0) {
      t.text += "\xef\xbf\xbd";
      ++i;
    } else {
      t.text.append(s, i, n);
      i += n;
    }
  }
  return t;
}

bool valid_keyword(const std::string& k) {
  if (k.empty() || k.size() > 79 || k.front() == ' ' || k.back() == ' ') return false;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(k[i]);
    if (!((c >= 32 && c <= 126) || c >= 161)) return false;
    if (c == ' ' && k[i + 1] == ' ') return false;
  }
  return true;
}

// libpng reports errors by longjmp: the state it sees, and the functions
// it calls, hold nothing that needs destroying.
struct EncodeState {
  std::string* out = nullptr;
  char message[200] = {};
};

void on_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<EncodeState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, std::size_t n) {
  auto* state = static_cast<EncodeState*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    state->out->append(reinterpret_cast<const char*>(data), n);
  } catch (...) {
    failed = true;
  }
  if (failed) png_error(png, "out of memory");
}
void on_flush(png_structp) {}

// The libpng calls, apart from any C++ object a longjmp could skip.
bool run_libpng(EncodeState& state, int width, int height, bool alpha, png_bytepp rows,
                png_textp texts, int text_count) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &state, on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (text_count) png_set_text(png, info, texts, text_count);
  png_write_info(png, info);
  if (!alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows are RGBA
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png(const image::Raster& raster, const std::vector<PngText>& text) {
  if (raster.width() <= 0 || raster.height() <= 0)
    throw std::invalid_argument("encode_png: a PNG image has at least one pixel");
  // Every object libpng reads from, made before it runs.
  std::vector<std::string> keys, texts;
  std::vector<bool> ascii;
  for (const PngText& t : text) {
    if (!valid_keyword(t.key))
      throw std::invalid_argument("encode_png: " + in_quotes(t.key) + " is not a PNG keyword");
    ChunkText c = chunk_text(t.text);
    keys.push_back(t.key);
    texts.push_back(std::move(c.text));
    ascii.push_back(c.ascii);
  }
  static char empty[] = "";
  std::vector<png_text> chunks(text.size());
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    png_text& c = chunks[k];
    c.compression = ascii[k] ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    c.key = keys[k].data();
    c.text = texts[k].data();
    c.text_length = ascii[k] ? texts[k].size() : 0;
    c.itxt_length = ascii[k] ? 0 : texts[k].size();
    c.lang = empty;
    c.lang_key = empty;
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(raster.height()));
  // libpng reads the rows only; its interface takes them as mutable.
  auto* base = const_cast<std::uint8_t*>(raster.bytes().data());
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = base + y * static_cast<std::size_t>(raster.width()) * 4;
  std::string out;
  out.reserve(raster.bytes().size() / 4 + 1024);
  EncodeState state;
  state.out = &out;
  if (!run_libpng(state, raster.width(), raster.height(), !raster.opaque(), rows.data(),
                  chunks.data(), static_cast<int>(chunks.size())))
    throw Error(ExitCode::kInternal,
                std::string("internal: libpng refused the picture alta made: ") +
                    (state.message[0] ? state.message : "out of memory"));
  return out;
}

void PngWriteOptions::validate() const {
  if (parametrization && !has_image_layout(*parametrization))
    throw UsageError("an image's parametrization has 2 coordinates, and " +
                     std::string(param::name(*parametrization)) + " (" + field("parametrization") +
                     ") has " + std::to_string(param::dimension(*parametrization)));
  if (!channel.empty() && !parse_channel(channel))
    throw UsageError("unknown channel " + in_quotes(channel) + " (" + field("channel") +
                     "): give its number from 1, R, G, B (Y: their luminance), X, Y, Z, or a "
                     "wavelength such as 550nm");
  if (exposure != 0 && (color_map || !channel.empty()))
    throw UsageError(field("exposure") +
                     " applies to previews of RGB values, not to colour maps (" +
                     field("color_map") + ", " + field("channel") + "), whose range " +
                     field("min") + " and " + field("max") + " set");
}

PngWriter::PngWriter(int fd, std::string name, PngWriteOptions options)
    : fd_(fd), name_(std::move(name)), options_(std::move(options)) {
  options_.validate();
  picture_.mode = options_.color_map || !options_.channel.empty() ? image::PictureMode::kColorMap
                                                                  : image::PictureMode::kPreview;
  picture_.color_map = options_.color_map.value_or(image::ColorMap::kViridis);
  picture_.log = options_.log;
  picture_.exposure = options_.exposure;
  picture_.min = options_.min;
  picture_.max = options_.max;
  picture_.decades = options_.decades;
  picture_.scale = options_.scale;
  picture_.color_bar = options_.color_bar;
  picture_.background = options_.background;
  picture_.transparent = options_.transparent;
  picture_.validate();
}

void PngWriter::begin(const stream::Header& h) {
  if (++datasets_ > 1)
    throw DataError("the stream holds more than one dataset, and a PNG image shows one");
  header_ = h;
  header_.parametrization = image_parametrization(h, options_.parametrization, "a PNG image shows");

  // What the picture shows: a preview of RGB (or XYZ) values, or one value.
  const bool rgb = is_rgb(h), xyz = is_xyz(h);
  if (picture_.mode == image::PictureMode::kPreview && !rgb && !xyz)
    picture_.mode = image::PictureMode::kColorMap;  // one value: viridis
  if (picture_.mode == image::PictureMode::kPreview) {
    source_ = rgb ? Source::kRgb : Source::kXyzToRgb;
    summary_.channel = rgb ? "R, G, B" : "R, G, B of X, Y, Z";
  } else if (options_.channel.empty()) {
    if (h.dim_out == 1) {
      source_ = Source::kChannel;
      channel_ = 0;
      summary_.channel = channel_name(h, 0);
    } else if (rgb) {
      source_ = Source::kRgbLuminance;
      summary_.channel = kLuminance;
    } else if (xyz) {
      source_ = Source::kChannel;
      channel_ = 1;
      summary_.channel = "Y";
    } else {
      throw DataError("the data has " + std::to_string(h.dim_out) + " values per sample (" +
                      channel_list(h) + "), and a colour map shows one: choose it with " +
                      field("channel"));
    }
  } else {
    const ChannelSpec spec = *parse_channel(options_.channel);
    int c = -1;
    if (spec.number) {
      c = spec.number <= h.dim_out ? spec.number - 1 : -1;
    } else if (spec.letter) {
      if (rgb && spec.letter == 'Y') {
        source_ = Source::kRgbLuminance;
        summary_.channel = kLuminance;
        c = 0;
      } else if (rgb || xyz) {
        const auto at = std::string_view(rgb ? "RGB" : "XYZ").find(spec.letter);
        c = at == std::string_view::npos ? -1 : static_cast<int>(at);
      } else if (spec.letter == 'Y' && h.dim_out == 1 && h.output_kind == K::kLuminance) {
        c = 0;
      }
    } else if (h.output_kind == K::kSpectral) {
      for (std::size_t k = 0; k < h.wavelengths.size(); ++k)
        if (h.wavelengths[k] == spec.nanometres) c = static_cast<int>(k);
    }
    if (c < 0)
      throw DataError("the data has no channel " + options_.channel + " (" + field("channel") +
                      "): its values are " + channel_list(h) +
                      (h.dim_out > 1 ? ", numbered from 1" : ""));
    if (source_ != Source::kRgbLuminance) {
      source_ = Source::kChannel;
      channel_ = c;
      summary_.channel = channel_name(h, c);
    }
  }
  picture_.validate();  // the mode the data chose may refuse a setting
  summary_.mode = picture_.mode == image::PictureMode::kPreview
                      ? "preview"
                      : std::string(image::name(picture_.color_map));
  const std::size_t per = picture_.mode == image::PictureMode::kPreview ? 3 : 1;
  if (h.sample_count && *h.sample_count <= kMaxGridPixels) {
    coords_.reserve(2 * *h.sample_count);
    values_.reserve(*h.sample_count * per);
  }
}

void PngWriter::append(const stream::SampleView& v) {
  stream::check_samples(v, summary_.samples, kContext, "PNG images");
  if (summary_.samples + v.count > kMaxGridPixels)
    throw DataError("the data holds more than " + std::to_string(kMaxGridPixels) +
                    " samples, the most pixels of an image alta writes");
  coords_.insert(coords_.end(), v.inputs.begin(), v.inputs.end());
  for (std::size_t s = 0; s < v.count; ++s) {
    const double* x = v.value(s);
    switch (source_) {
      case Source::kChannel:
        values_.push_back(x[channel_]);
        break;
      case Source::kRgb:
        values_.insert(values_.end(), x, x + 3);
        break;
      case Source::kRgbLuminance:
        values_.push_back(image::luminance(x[0], x[1], x[2]));
        break;
      case Source::kXyzToRgb:
        for (const auto& row : kXyzToRgb)
          values_.push_back(row[0] * x[0] + row[1] * x[1] + row[2] * x[2]);
        break;
    }
  }
  summary_.samples += v.count;
}

void PngWriter::finish() {
  if (summary_.samples == 0)
    throw DataError("the dataset holds no sample, and an image needs at least one");
  const param::Parametrization p = header_.parametrization;
  const SampleGrid grid = place_on_grid(p, coords_, kContext);
  std::vector<double>().swap(coords_);
  summary_.layout = grid.layout;
  summary_.grid = describe_grid(grid);
  summary_.moved = grid.moved;
  summary_.empty = grid.empty;

  image::ValueImage values;
  values.width = grid.width();
  values.height = grid.height();
  values.channels = picture_.mode == image::PictureMode::kPreview ? 3 : 1;
  const std::size_t per = static_cast<std::size_t>(values.channels);
  values.values.assign(grid.owner.size() * per, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t cell = 0; cell < grid.owner.size(); ++cell)
    if (const std::uint32_t o = grid.owner[cell])
      std::copy_n(&values_[(o - 1) * per], per, &values.values[cell * per]);
  std::vector<double>().swap(values_);
  const image::Picture pic = image::render_picture(values, picture_);
  summary_.scale = pic.scale;
  summary_.scale_factor = pic.scale_factor;
  summary_.color_bar = pic.color_bar;
  summary_.width = pic.raster.width();
  summary_.height = pic.raster.height();
  summary_.below = pic.below;
  summary_.not_positive = pic.not_positive;
  summary_.above = pic.above;

  const ImageLayout& l = grid.layout;
  const std::string range = format_double(pic.scale.lo) + " " + format_double(pic.scale.hi);
  const std::string scale_name = pic.scale.log ? "log" : "linear";
  const bool preview = picture_.mode == image::PictureMode::kPreview;
  const std::string background =
      options_.transparent ? "transparent" : "sRGB " + pixel_text(options_.background);
  std::string description = std::string(param::name(p)) + " data, " + std::to_string(l.width) +
                            " x " + std::to_string(l.height) + " pixels (" + summary_.grid +
                            "): x0 along the columns from " + format_double(l.min[0]) + " to " +
                            format_double(l.max[0]) + ", x1 up the rows from " +
                            format_double(l.min[1]) + " to " + format_double(l.max[1]) + "; ";
  if (preview)
    description += "a preview of " + summary_.channel + ": linear values times 2^" +
                   format_double(options_.exposure) + " on a " + scale_name + " scale from " +
                   format_double(pic.scale.lo) + " to " + format_double(pic.scale.hi) +
                   " as light from black to white, sRGB-encoded";
  else
    description += "the " + summary_.mode + " colour map of " + summary_.channel + " on a " +
                   scale_name + " scale from " + format_double(pic.scale.lo) + " to " +
                   format_double(pic.scale.hi);
  description += "; each data pixel " + std::to_string(pic.scale_factor) + " x " +
                 std::to_string(pic.scale_factor) + " picture pixels; pixels without a sample " +
                 (options_.transparent ? "transparent" : "in " + background);
  std::string metadata, history;
  for (const auto& m : header_.metadata)
    metadata += (metadata.empty() ? "" : "\n") + m.key + " " + m.value;
  for (const auto& entry : header_.history) history += (history.empty() ? "" : "\n") + entry;
  std::vector<PngText> text = {
      {"Software", "alta " + std::string(library_version())},
      {"Description", description},
      {"alta.parametrization", std::string(param::name(p))},
      {"alta.min", format_double(l.min[0]) + " " + format_double(l.min[1])},
      {"alta.max", format_double(l.max[0]) + " " + format_double(l.max[1])},
      {"alta.grid", summary_.grid},
  };
  if (grid.axes_recorded) {
    text.push_back({"alta.x0", numbers(grid.columns)});
    text.push_back({"alta.x1", numbers(grid.rows)});
  }
  text.push_back({"alta.mode", preview ? "preview" : "colormap " + summary_.mode});
  text.push_back({"alta.channel", summary_.channel});
  text.push_back({"alta.scale", scale_name});
  text.push_back({"alta.range", range});
  if (preview) text.push_back({"alta.exposure", format_double(options_.exposure)});
  text.push_back({"alta.pixels", std::to_string(pic.scale_factor)});
  text.push_back({"alta.data", std::to_string(pic.data_x) + " " + std::to_string(pic.data_y) + " " +
                                   std::to_string(l.width * pic.scale_factor) + " " +
                                   std::to_string(l.height * pic.scale_factor)});
  text.push_back({"alta.background", background});
  text.push_back({"alta.outputKind", std::string(param::name(header_.output_kind))});
  text.push_back({"alta.units", std::string(param::name(header_.units))});
  if (!metadata.empty()) text.push_back({"alta.metadata", metadata});
  if (!history.empty()) text.push_back({"alta.history", history});
  file_ = encode_png(pic.raster, text);
  made_ = true;
}

void PngWriter::write() {
  if (!made_) throw DataError("no dataset was given to make a PNG image of");
  FdWriter out(fd_, name_);
  out.write(file_);
  out.flush();
}

}  // namespace alta::io
