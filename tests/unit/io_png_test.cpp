// PNG pictures (alta/io/png.h), read back through libpng's own reading
// interface: the encoder's chunks and pixels, and the writer's pictures of
// small datasets whose pixels are worked out from the definitions.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <csetjmp>
#include <cstring>
#include <functional>
#include <map>

#include "alta/error.h"
#include "alta/image/color_map.h"
#include "alta/image/tone_map.h"
#include "alta/io/png.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

using P = param::Parametrization;
using image::Rgba8;
using stream::Header;
using stream::SampleBlock;
using test::TempFile;

struct Decoded {
  int width = 0, height = 0, color_type = -1;
  std::vector<std::uint8_t> rgba;  // 4 per pixel, top row first
  int srgb_intent = -1;            // -1: no sRGB chunk
  int gamma = 0;                   // gAMA, fixed point; 0: none
  bool chrm = false;
  std::map<std::string, std::string> text;
  std::map<std::string, int> compression;  // tEXt -1, iTXt 0 (PNG_ITXT_COMPRESSION_NONE)

  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

struct Reader {
  const std::string* bytes;
  std::size_t at = 0;
};

void read_bytes(png_structp png, png_bytep out, std::size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes->size()) png_error(png, "read past the end");
  std::memcpy(out, r->bytes->data() + r->at, n);
  r->at += n;
}

// libpng's calls, apart from C++ objects a longjmp would skip.
bool read_png(Reader& reader, png_structp png, png_infop info, std::vector<png_bytep>& rows,
              std::vector<std::uint8_t>& pixels) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &reader, read_bytes);
  png_read_info(png, info);
  if (!(png_get_color_type(png, info) & PNG_COLOR_MASK_ALPHA))
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  const std::size_t w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  pixels.resize(w * h * 4);
  rows.resize(h);
  for (std::size_t y = 0; y < h; ++y) rows[y] = pixels.data() + y * w * 4;
  png_read_image(png, rows.data());
  png_read_end(png, info);
  return true;
}

Decoded decode(const std::string& bytes) {
  Decoded d;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  Reader reader{&bytes};
  std::vector<png_bytep> rows;
  const bool ok = read_png(reader, png, info, rows, d.rgba);
  EXPECT_TRUE(ok) << "libpng could not read the file";
  if (ok) {
    d.width = static_cast<int>(png_get_image_width(png, info));
    d.height = static_cast<int>(png_get_image_height(png, info));
    d.color_type = png_get_color_type(png, info);
    int intent = 0;
    if (png_get_sRGB(png, info, &intent)) d.srgb_intent = intent;
    png_fixed_point g = 0;
    if (png_get_gAMA_fixed(png, info, &g)) d.gamma = static_cast<int>(g);
    d.chrm = png_get_valid(png, info, PNG_INFO_cHRM) != 0;
    png_textp text = nullptr;
    const int n = png_get_text(png, info, &text, nullptr);
    for (int k = 0; k < n; ++k) {
      const std::size_t len = text[k].compression > 0 ? text[k].itxt_length : text[k].text_length;
      d.text[text[k].key] = std::string(text[k].text, len);
      d.compression[text[k].key] = text[k].compression;
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return d;
}

TEST(PngEncoder, PixelsAndChunksReadBack) {
  image::Raster r(3, 2, {10, 20, 30, 255});
  r.set(2, 1, {250, 128, 1, 255});
  const std::string file = encode_png(r, {{"Title", "a test"}, {"alta.x", "two\nlines"}});
  const Decoded d = decode(file);
  EXPECT_EQ(d.width, 3);
  EXPECT_EQ(d.height, 2);
  EXPECT_EQ(d.color_type, PNG_COLOR_TYPE_RGB);  // opaque: no alpha stored
  EXPECT_EQ(d.at(0, 0), (Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(d.at(2, 1), (Rgba8{250, 128, 1, 255}));
  EXPECT_EQ(d.srgb_intent, PNG_sRGB_INTENT_PERCEPTUAL);
  EXPECT_EQ(d.gamma, 45455);  // sRGB's gAMA: 1 / 2.2
  EXPECT_TRUE(d.chrm);
  EXPECT_EQ(d.text.at("Title"), "a test");
  EXPECT_EQ(d.text.at("alta.x"), "two\nlines");
  EXPECT_EQ(d.compression.at("Title"), PNG_TEXT_COMPRESSION_NONE);
  // The same picture, the same bytes: no time in the file.
  EXPECT_EQ(encode_png(r, {{"Title", "a test"}, {"alta.x", "two\nlines"}}), file);
  EXPECT_EQ(file.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(file.find("tIME"), std::string::npos);
}

TEST(PngEncoder, AlphaOnlyWhenNeeded) {
  image::Raster r(2, 1, {1, 2, 3, 255});
  r.set(1, 0, {4, 5, 6, 0});
  const Decoded d = decode(encode_png(r, {}));
  EXPECT_EQ(d.color_type, PNG_COLOR_TYPE_RGB_ALPHA);
  EXPECT_EQ(d.at(0, 0), (Rgba8{1, 2, 3, 255}));
  EXPECT_EQ(d.at(1, 0), (Rgba8{4, 5, 6, 0}));
}

TEST(PngEncoder, TextBeyondAsciiIsUtf8) {
  const Decoded d =
      decode(encode_png(image::Raster(1, 1), {{"a", "θh \xff end"}, {"b", "nul\0x"}}));
  EXPECT_EQ(d.compression.at("a"), PNG_ITXT_COMPRESSION_NONE);
  EXPECT_EQ(d.text.at("a"), "θh \xef\xbf\xbd end");  // the stray byte as U+FFFD
  EXPECT_EQ(d.text.at("b"), "nul");                  // a C string literal: the NUL ends it
  const Decoded e = decode(encode_png(image::Raster(1, 1), {{"b", std::string("nul\0x", 5)}}));
  EXPECT_EQ(e.text.at("b"), "nul\xef\xbf\xbdx");
  EXPECT_THROW(encode_png(image::Raster(1, 1), {{"", "x"}}), std::invalid_argument);
  EXPECT_THROW(encode_png(image::Raster(1, 1), {{" lead", "x"}}), std::invalid_argument);
  EXPECT_THROW(encode_png(image::Raster(1, 1), {{"two  spaces", "x"}}), std::invalid_argument);
  EXPECT_THROW(encode_png(image::Raster(1, 1), {{std::string(80, 'k'), "x"}}),
               std::invalid_argument);
  EXPECT_THROW(encode_png(image::Raster(0, 0), {}), std::invalid_argument);
}

struct Dataset {
  Header header;
  SampleBlock samples;
};

// Every pixel of ALTA's layout of p at w x h, row 0 first, values
// value(i, j, c); skip(i, j) leaves a pixel without a sample.
Dataset grid(P p, int w, int h, param::OutputKind kind, int dim_out,
             const std::function<double(int, int, int)>& value,
             const std::function<bool(int, int)>& skip = nullptr) {
  const ImageLayout l = default_image_layout(p, w, h);
  Dataset d;
  d.header.parametrization = p;
  d.header.dim_in = 2;
  d.header.output_kind = kind;
  d.header.units = param::Units::kPerSteradian;
  d.header.dim_out = dim_out;
  d.header.metadata = {{"SAMPLE", "\"grid\""}};
  d.header.history = {"alta-eval m --grid x", "alta-write-png"};
  d.samples.reset(2, dim_out, false);
  std::vector<double> v(dim_out);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (skip && skip(i, j)) continue;
      const auto x = pixel_position(l, i, j);
      for (int c = 0; c < dim_out; ++c) v[c] = value(i, j, c);
      d.samples.push_back(x.data(), v.data());
    }
  return d;
}

Decoded write_picture(const Dataset& d, const PngWriteOptions& o = {},
                      PngWriteSummary* summary = nullptr) {
  TempFile out("out.png");
  const int fd = out.open_for_writing();
  PngWriter w(fd, out.path(), o);
  stream::copy_dataset(d.header, d.samples, w);
  w.write();
  ::close(fd);
  if (summary) *summary = w.summary();
  return decode(out.read());
}

std::uint8_t code(double linear) { return image::to_8bit(image::srgb_encode(linear)); }

TEST(PngWriter, PreviewOfRgbRowZeroAtTheBottom) {
  // 4 x 2 in STARK_2D, R = i / 4, G = j / 2, B = 0.5: each pixel is 2 x 2.
  const auto d = grid(P::kStark2d, 4, 2, param::OutputKind::kRgb, 3, [](int i, int j, int c) {
    return c == 0 ? i / 4.0 : c == 1 ? j / 2.0 : 0.5;
  });
  PngWriteOptions o;
  o.scale = 2;
  PngWriteSummary s;
  const Decoded p = write_picture(d, o, &s);
  ASSERT_EQ(p.width, 8);
  ASSERT_EQ(p.height, 4);
  EXPECT_EQ(p.color_type, PNG_COLOR_TYPE_RGB);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const int i = x / 2, j = 1 - y / 2;  // the top row is data row 1
      EXPECT_EQ(p.at(x, y), (Rgba8{code(i / 4.0), code(j / 2.0), 188, 255})) << x << ", " << y;
    }
  EXPECT_EQ(s.mode, "preview");
  EXPECT_EQ(s.channel, "R, G, B");
  EXPECT_EQ(s.grid, "ALTA's layout of STARK_2D");
  EXPECT_EQ(p.text.at("alta.parametrization"), "STARK_2D");
  EXPECT_EQ(p.text.at("alta.min"), "0 0");
  EXPECT_EQ(p.text.at("alta.max"), "1 1");
  EXPECT_EQ(p.text.at("alta.mode"), "preview");
  EXPECT_EQ(p.text.at("alta.channel"), "R, G, B");
  EXPECT_EQ(p.text.at("alta.scale"), "linear");
  EXPECT_EQ(p.text.at("alta.range"), "0 1");
  EXPECT_EQ(p.text.at("alta.exposure"), "0");
  EXPECT_EQ(p.text.at("alta.pixels"), "2");
  EXPECT_EQ(p.text.at("alta.data"), "0 0 8 4");
  EXPECT_EQ(p.text.at("alta.outputKind"), "rgb");
  EXPECT_EQ(p.text.at("alta.metadata"), "SAMPLE \"grid\"");
  EXPECT_EQ(p.text.at("alta.history"), "alta-eval m --grid x\nalta-write-png");
  EXPECT_EQ(p.text.at("Software").rfind("alta ", 0), 0u);
  EXPECT_NE(p.text.at("Description").find("a preview of R, G, B"), std::string::npos);
  EXPECT_EQ(p.text.count("alta.x0"), 0u);  // the layout's formula gives the columns
  EXPECT_EQ(p.srgb_intent, PNG_sRGB_INTENT_PERCEPTUAL);
}

TEST(PngWriter, ColorMapOfOneChannelWithItsBar) {
  // Luminance data 0 .. 3 over a 2 x 2 grid: viridis from 0 to 3, a bar.
  const auto d = grid(P::kRusinThTd, 2, 2, param::OutputKind::kLuminance, 1,
                      [](int i, int j, int) { return i + 2.0 * j; });
  PngWriteOptions o;
  o.scale = 40;
  PngWriteSummary s;
  const Decoded p = write_picture(d, o, &s);
  EXPECT_EQ(s.mode, "viridis");
  EXPECT_EQ(s.channel, "Y");
  EXPECT_TRUE(s.color_bar);
  EXPECT_EQ(p.text.at("alta.mode"), "colormap viridis");
  EXPECT_EQ(p.text.at("alta.range"), "0 3");
  EXPECT_EQ(p.text.count("alta.exposure"), 0u);
  int x0 = 0, y0 = 0, w = 0, h = 0;
  ASSERT_EQ(std::sscanf(p.text.at("alta.data").c_str(), "%d %d %d %d", &x0, &y0, &w, &h), 4);
  EXPECT_EQ(w, 80);
  EXPECT_EQ(h, 80);
  EXPECT_GT(p.width, x0 + w + 20);  // room for the bar and its numbers
  const auto viridis = [](double t) { return image::map_color(image::ColorMap::kViridis, t); };
  EXPECT_EQ(p.at(x0, y0 + h - 1), viridis(0));  // (0, 0), bottom left: 0
  EXPECT_EQ(p.at(x0 + w - 1, y0 + h - 1), viridis(1 / 3.0));
  EXPECT_EQ(p.at(x0, y0), viridis(2 / 3.0));           // (0, 1), top left: 2
  EXPECT_EQ(p.at(x0 + w - 1, y0), viridis(1));         // 3
  EXPECT_EQ(p.at(0, 0), (Rgba8{128, 128, 128, 255}));  // the margin
}

TEST(PngWriter, ChannelsChosen) {
  const auto d = grid(P::kStark2d, 2, 1, param::OutputKind::kRgb, 3,
                      [](int i, int, int c) { return (i + 1) * (c + 1) * 0.1; });
  PngWriteOptions o;
  o.scale = 1;
  o.color_bar = false;
  o.color_map = image::ColorMap::kViridis;
  PngWriteSummary s;
  write_picture(d, o, &s);  // RGB in a colour map: the luminance
  EXPECT_EQ(s.channel, "Y = 0.2126 R + 0.7152 G + 0.0722 B");
  EXPECT_DOUBLE_EQ(s.scale.lo, 0.2126 * 0.1 + 0.7152 * 0.2 + 0.0722 * 0.3);
  o.channel = "B";
  write_picture(d, o, &s);
  EXPECT_EQ(s.channel, "B");
  EXPECT_DOUBLE_EQ(s.scale.hi, 0.6);
  o.channel = "2";
  write_picture(d, o, &s);
  EXPECT_EQ(s.channel, "G");
  EXPECT_DOUBLE_EQ(s.scale.hi, 0.4);
  o.color_map.reset();  // a channel alone asks for a colour map
  EXPECT_EQ(write_picture(d, o, &s).text.at("alta.mode"), "colormap viridis");

  // Spectral data: a wavelength or a number, nothing by default.
  auto sp = grid(P::kStark2d, 2, 1, param::OutputKind::kSpectral, 3,
                 [](int i, int, int c) { return i + 10.0 * c; });
  sp.header.wavelengths = {450, 550, 650.5};
  o.channel = "650.5nm";
  write_picture(sp, o, &s);
  EXPECT_EQ(s.channel, "650.5nm");
  EXPECT_EQ(s.scale.lo, 20);
  o.channel = "";
  try {
    write_picture(sp, o);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("the data has 3 values per sample (450nm, 550nm, "
                                         "650.5nm), and a colour map shows one: choose it "
                                         "with channel"),
              std::string::npos)
        << e.what();
  }
  o.channel = "500nm";
  try {
    write_picture(sp, o);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no channel 500nm"), std::string::npos) << e.what();
  }
  o.channel = "4";
  EXPECT_THROW(write_picture(d, o), DataError);
  o.channel = "X";
  EXPECT_THROW(write_picture(d, o), DataError);
  o.channel = "red";
  EXPECT_THROW(PngWriter(1, "x", o), UsageError);
}

TEST(PngWriter, XyzPreviewIsConvertedToSrgb) {
  // D65 white in XYZ (0.9505, 1, 1.089) is sRGB white, to IEC's four digits.
  const auto d = grid(P::kStark2d, 1, 1, param::OutputKind::kXyz, 3, [](int, int, int c) {
    return std::array<double, 3>{0.9505, 1.0, 1.089}[c] * 0.5;
  });
  PngWriteOptions o;
  o.scale = 1;
  const Decoded p = write_picture(d, o);
  EXPECT_NEAR(p.at(0, 0).r, 188, 1);
  EXPECT_NEAR(p.at(0, 0).g, 188, 1);
  EXPECT_NEAR(p.at(0, 0).b, 188, 1);
  EXPECT_EQ(p.text.at("alta.channel"), "R, G, B of X, Y, Z");
}

TEST(PngWriter, PixelsWithoutASample) {
  // STARK_2D's quarter disk, the pixels outside it dropped as alta-read-exr
  // drops them: background, or transparent.
  const auto d = grid(
      P::kStark2d, 4, 4, param::OutputKind::kLuminance, 1, [](int i, int j, int) { return i + j; },
      [](int i, int j) { return (2 * i + 1) * (2 * i + 1) + (2 * j + 1) * (2 * j + 1) > 64; });
  PngWriteOptions o;
  o.scale = 1;
  o.color_bar = false;
  o.background = {1, 2, 3, 255};
  PngWriteSummary s;
  Decoded p = write_picture(d, o, &s);
  EXPECT_EQ(s.empty, 3u);
  EXPECT_EQ(p.at(3, 0), (Rgba8{1, 2, 3, 255}));  // (3, 3), the top right
  EXPECT_EQ(p.at(0, 0).a, 255);
  EXPECT_EQ(p.text.at("alta.background"), "sRGB 1 2 3");
  o.transparent = true;
  p = write_picture(d, o);
  EXPECT_EQ(p.color_type, PNG_COLOR_TYPE_RGB_ALPHA);
  EXPECT_EQ(p.at(3, 0).a, 0);
  EXPECT_EQ(p.at(2, 0).a, 0);
  EXPECT_EQ(p.at(3, 1).a, 0);
  EXPECT_EQ(p.at(2, 1).a, 255);
  EXPECT_EQ(p.text.at("alta.background"), "transparent");
}

TEST(PngWriter, ARectilinearGridRecordsItsPositions) {
  // MERL's theta_h bins: columns at (i / 4)^2 * pi / 2, evenly spaced in
  // their square root; rows at j degrees.
  Dataset d;
  d.header.parametrization = P::kRusinThTd;
  d.header.dim_in = 2;
  d.header.output_kind = param::OutputKind::kLuminance;
  d.header.dim_out = 1;
  d.samples.reset(2, 1, false);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const double x[2] = {(i / 4.0) * (i / 4.0) * std::numbers::pi / 2,
                           j * std::numbers::pi / 180};
      const double v = i;
      d.samples.push_back(x, &v);
    }
  PngWriteOptions o;
  o.scale = 1;
  o.color_bar = false;
  PngWriteSummary s;
  const Decoded p = write_picture(d, o, &s);
  EXPECT_EQ(s.grid, "the samples' rectilinear grid");
  ASSERT_EQ(p.width, 4);
  ASSERT_EQ(p.height, 3);
  EXPECT_EQ(p.at(0, 2), image::map_color(image::ColorMap::kViridis, 0));
  EXPECT_EQ(p.at(3, 0), image::map_color(image::ColorMap::kViridis, 1));
  EXPECT_EQ(p.text.at("alta.x0").substr(0, 2), "0 ");
  EXPECT_EQ(p.text.count("alta.x1"), 1u);
}

void expect_data_error(const Dataset& d, const PngWriteOptions& o, const std::string& words) {
  try {
    write_picture(d, o);
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(PngWriter, DataAPictureCannotShow) {
  auto d = grid(P::kStark2d, 2, 2, param::OutputKind::kLuminance, 1,
                [](int i, int j, int) { return i + j; });
  // A sample off the grid.
  auto off = d;
  const double x[2] = {0.7, 0.25}, v = 1;
  off.samples.push_back(x, &v);
  expect_data_error(off, {}, "cannot write a PNG image: sample 5 (at 0.7, 0.25)");
  // Two on one pixel.
  auto twice = d;
  const double y[2] = {0.25, 0.25};
  twice.samples.push_back(y, &v);
  expect_data_error(twice, {}, "are on the same pixel");
  // 3 coordinates; UNKNOWN_INPUT without a parametrization.
  auto three = d;
  three.header.parametrization = P::kRusinThTdPd;
  three.header.dim_in = 3;
  three.samples.reset(3, 1, false);
  expect_data_error(three, {}, "shows a dataset of 2 coordinates, and this one has 3");
  auto unknown = d;
  unknown.header.parametrization = P::kUnknownInput;
  expect_data_error(unknown, {}, "UNKNOWN_INPUT");
  PngWriteOptions stark;
  stark.parametrization = P::kStark2d;
  stark.scale = 1;
  EXPECT_EQ(write_picture(unknown, stark).text.at("alta.parametrization"), "STARK_2D");
  // No sample; a log scale of values none of which is positive.
  auto none = d;
  none.samples.reset(2, 1, false);
  expect_data_error(none, {}, "no sample");
  auto negative =
      grid(P::kStark2d, 2, 2, param::OutputKind::kLuminance, 1, [](int, int, int) { return -1.0; });
  PngWriteOptions log;
  log.log = true;
  expect_data_error(negative, log, "no value is positive");
  // Two datasets.
  TempFile out("two.png");
  const int fd = out.open_for_writing();
  PngWriter w(fd, out.path());
  stream::copy_dataset(d.header, d.samples, w);
  EXPECT_THROW(w.begin(d.header), DataError);
  ::close(fd);
  PngWriter never(1);
  EXPECT_THROW(never.write(), DataError);
}

TEST(PngWriter, SettingsTheDataRefuses) {
  const auto one = grid(P::kStark2d, 2, 1, param::OutputKind::kLuminance, 1,
                        [](int i, int, int) { return i + 1.0; });
  PngWriteOptions o;
  o.exposure = 1;  // one channel: a colour map, which takes no exposure
  TempFile out("x.png");
  const int fd = out.open_for_writing();
  PngWriter w(fd, out.path(), o);
  try {
    w.begin(one.header);
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("exposure applies to previews"), std::string::npos)
        << e.what();
  }
  ::close(fd);
  o.color_map = image::ColorMap::kMagma;
  EXPECT_THROW(PngWriter(1, "x", o), UsageError);
  PngWriteOptions p;
  p.parametrization = P::kRusinThTdPd;
  EXPECT_THROW(PngWriter(1, "x", p), UsageError);
}

TEST(PngWriter, AFullDiskIsAnIoError) {
  const int fd = ::open("/dev/full", O_WRONLY);
  if (fd < 0) GTEST_SKIP() << "no /dev/full";
  const auto d = grid(P::kStark2d, 2, 2, param::OutputKind::kLuminance, 1,
                      [](int i, int j, int) { return i + j; });
  PngWriter w(fd, "stdout");
  stream::copy_dataset(d.header, d.samples, w);
  try {
    w.write();
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::kIoError);
  }
  ::close(fd);
}

}  // namespace
}  // namespace alta::io
