#include <ImfStandardAttributes.h>
#include <gtest/gtest.h>
#include <half.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include "alta/error.h"
#include "alta/io/exr.h"
#include "alta/stream/sink.h"
#include "exr_files.h"
#include "test_util.h"

namespace alta::io {
namespace {

using P = param::Parametrization;
using stream::Header;
using stream::SampleBlock;
using stream::SampleCollector;
using test::TempFile;

struct Dataset {
  Header header;
  SampleBlock samples;
};

// Every pixel of layout l, row 0 first, with values value(i, j, c).
Dataset grid(const ImageLayout& l, param::OutputKind kind, int dim_out,
             const std::function<double(int, int, int)>& value) {
  Dataset d;
  d.header.parametrization = l.parametrization;
  d.header.dim_in = 2;
  d.header.output_kind = kind;
  d.header.units = param::Units::kPerSteradian;
  d.header.dim_out = dim_out;
  d.header.metadata = {{"SAMPLE", "\"grid\""}, {"#", "a comment\nover two lines"}, {"SAMPLE", ""}};
  d.header.history = {"alta-eval m --grid x", "alta-clip --max 1"};
  d.samples.reset(2, dim_out, false);
  std::vector<double> v(dim_out);
  for (int j = 0; j < l.height; ++j)
    for (int i = 0; i < l.width; ++i) {
      const auto x = pixel_position(l, i, j);
      for (int c = 0; c < dim_out; ++c) v[c] = value(i, j, c);
      d.samples.push_back(x.data(), v.data());
    }
  return d;
}

// A value that is a float, different at every pixel and channel.
double float_value(int i, int j, int c) {
  return static_cast<float>(0.001 * (i + 1) + 0.1 * j + 0.37 * c + 1e-5 * i * j);
}

std::string write_image(const Dataset& d, const ExrWriteOptions& options = {},
                        ExrWriteSummary* summary = nullptr) {
  TempFile out("out.exr");
  const int fd = out.open_for_writing();
  ExrWriter w(fd, out.path(), options);
  w.begin(d.header);
  // In blocks of 7, as a stream would cut them.
  const auto v = d.samples.view();
  for (std::size_t s = 0; s < v.count; s += 7) {
    const std::size_t n = std::min<std::size_t>(7, v.count - s);
    w.append({n,
              2,
              v.dim_out,
              v.inputs.subspan(2 * s, 2 * n),
              v.values.subspan(s * v.dim_out, n * v.dim_out),
              {},
              {}});
  }
  w.finish();
  w.write();
  ::close(fd);
  if (summary) *summary = w.summary();
  return out.read();
}

SampleCollector::Dataset read_image(const std::string& bytes, const ExrReadOptions& options = {},
                                    ExrReadSummary* summary = nullptr) {
  TempFile f("in.exr");
  f.write(bytes);
  SampleCollector c;
  const auto s = read_exr(f.path(), c, options);
  if (summary) *summary = s;
  EXPECT_EQ(c.datasets().size(), 1u);
  return std::move(c.datasets().at(0));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_same_header(const Header& got, const Header& want) {
  EXPECT_EQ(got.parametrization, want.parametrization);
  EXPECT_EQ(got.dim_in, want.dim_in);
  EXPECT_EQ(got.output_kind, want.output_kind);
  EXPECT_EQ(got.units, want.units);
  EXPECT_EQ(got.dim_out, want.dim_out);
  EXPECT_EQ(got.wavelengths, want.wavelengths);
  EXPECT_EQ(got.metadata, want.metadata);
  EXPECT_EQ(got.history, want.history);
}

ExrReadOptions keeping_all() {
  ExrReadOptions o;
  o.keep_invalid = true;
  return o;
}

ExrWriteOptions float_pixels() {
  ExrWriteOptions o;
  o.float_pixels = true;
  return o;
}

TEST(Exr, FloatRoundTripIsExactForEveryParametrization) {
  for (P p : param::all_parametrizations()) {
    if (!has_image_layout(p)) continue;
    const ImageLayout l = default_image_layout(p, 9, 6);
    const Dataset d = grid(l, param::OutputKind::kRgb, 3, float_value);
    ExrWriteSummary ws;
    const std::string image = write_image(d, float_pixels(), &ws);
    EXPECT_TRUE(ws.alta_layout) << param::name(p);
    EXPECT_FALSE(ws.axes_recorded) << param::name(p);
    EXPECT_EQ(ws.layout, l);
    ExrReadSummary rs;
    const auto back = read_image(image, keeping_all(), &rs);
    EXPECT_TRUE(rs.alta_image);
    expect_same_header(back.header, d.header);
    EXPECT_EQ(back.samples.inputs(), d.samples.inputs()) << param::name(p);
    EXPECT_EQ(back.samples.values(), d.samples.values()) << param::name(p);
  }
}

TEST(Exr, RgbLuminanceSpectralXyzAndOtherValues) {
  const ImageLayout l = default_image_layout(P::kRusinThTd, 5, 4);
  struct Kind {
    param::OutputKind kind;
    int dim;
    std::vector<double> wavelengths;
    std::vector<std::string> channels;
  };
  for (const Kind& k : std::vector<Kind>{
           {param::OutputKind::kRgb, 3, {}, {"B", "G", "R"}},
           {param::OutputKind::kLuminance, 1, {}, {"Y"}},
           {param::OutputKind::kXyz, 3, {}, {"B", "G", "R"}},
           {param::OutputKind::kSpectral,
            4,
            {380, 412.5, 550, 1e3},
            {"T.1000nm", "T.380nm", "T.412,5nm", "T.550nm"}},
           {param::OutputKind::kUnspecified, 2, {}, {"V0", "V1"}},
           {param::OutputKind::kUnspecified, 1, {}, {"Y"}},
       }) {
    Dataset d = grid(l, k.kind, k.dim, float_value);
    d.header.wavelengths = k.wavelengths;
    TempFile f("kind.exr");
    f.write(write_image(d, float_pixels()));
    Imf::InputFile file(f.path().c_str());
    std::vector<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      names.push_back(it.name());
    EXPECT_EQ(names, k.channels);
    // XYZ in R, G and B, said by the chromaticities OpenEXR prescribes.
    EXPECT_EQ(Imf::hasChromaticities(file.header()), k.kind == param::OutputKind::kXyz);
    if (k.kind == param::OutputKind::kXyz) {
      const Imf::Chromaticities& ch = Imf::chromaticities(file.header());
      EXPECT_EQ(ch.red, Imath::V2f(1, 0));
      EXPECT_EQ(ch.green, Imath::V2f(0, 1));
      EXPECT_EQ(ch.blue, Imath::V2f(0, 0));
    }
    SampleCollector c;
    read_exr(f.path(), c);
    const auto& back = c.datasets().at(0);
    expect_same_header(back.header, d.header);
    EXPECT_EQ(back.samples.values(), d.samples.values());
  }
}

// The largest error of rounding x to half through float: half's 11
// significant bits round to within 2^-11 of |x| for normal halves (|x| >=
// 2^-14), to within half the smallest subnormal, 2^-25, below; the first
// rounding to float adds at most 2^-24 of |x|.
double half_bound(double x) {
  const double a = std::abs(x);
  return (a >= std::ldexp(1.0, -14) ? std::ldexp(a, -11) : std::ldexp(1.0, -25)) +
         std::ldexp(a, -24);
}

TEST(Exr, HalfPixelsAreWithinHalfsRounding) {
  const ImageLayout l = default_image_layout(P::kStark2d, 64, 64);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1, 2);
  std::uniform_int_distribution<int> exponent(-26, 15);
  std::vector<double> values(64 * 64 * 3);
  for (double& v : values) v = std::ldexp(mantissa(rng), exponent(rng)) * (rng() % 2 ? 1 : -1);
  values[0] = 65504;     // the largest half
  values[1] = 65519.99;  // rounds down to it
  values[2] = 0;
  const Dataset d = grid(l, param::OutputKind::kRgb, 3,
                         [&](int i, int j, int c) { return values[(j * 64 + i) * 3 + c]; });
  const auto back = read_image(write_image(d), keeping_all());
  ASSERT_EQ(back.samples.values().size(), values.size());
  double worst_normal = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double x = values[k], h = back.samples.values()[k];
    ASSERT_LE(std::abs(h - x), half_bound(x)) << x;
    // The same as OpenEXR's own half of the float.
    EXPECT_EQ(h, static_cast<float>(Imath::half(static_cast<float>(x)))) << x;
    if (std::abs(x) >= std::ldexp(1.0, -14))
      worst_normal = std::max(worst_normal, std::abs(h - x) / std::abs(x));
  }
  // The bound is the real one: some value comes close to it.
  EXPECT_GT(worst_normal, 0.99 * std::ldexp(1.0, -11));
  EXPECT_EQ(back.samples.values()[1], 65504.0);
  EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
}

TEST(Exr, HalfPixelsRefuseValuesBeyondHalf) {
  const ImageLayout l = default_image_layout(P::kStark2d, 2, 2);
  const Dataset d = grid(l, param::OutputKind::kLuminance, 1,
                         [](int i, int j, int) { return i == 1 && j == 1 ? 65520.0 : 1.0; });
  const std::string e = error_of([&] { write_image(d); });
  EXPECT_NE(e.find("sample 4 (at 0.75, 0.75): its value in channel 1, 65520"), std::string::npos)
      << e;
  EXPECT_NE(e.find("float_pixels"), std::string::npos) << e;
  EXPECT_NO_THROW(write_image(d, float_pixels()));
  const Dataset huge =
      grid(l, param::OutputKind::kLuminance, 1, [](int, int, int) { return 1e300; });
  EXPECT_NE(error_of([&] { write_image(huge, float_pixels()); }).find("32-bit"), std::string::npos);
}

// Every compression, on both pixel types: exact unless it is lossy there,
// as exr_compression_is_lossy says.
TEST(Exr, EveryCompression) {
  const ImageLayout l = default_image_layout(P::kStark2d, 40, 36);
  const Dataset d = grid(l, param::OutputKind::kRgb, 3, float_value);
  for (auto name : exr_compressions())
    for (bool f : {false, true}) {
      ExrWriteOptions o;
      o.compression = std::string(name);
      o.float_pixels = f;
      const auto back = read_image(write_image(d, o), keeping_all());
      ASSERT_EQ(back.samples.values().size(), d.samples.values().size());
      EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
      std::size_t differ = 0;
      for (std::size_t k = 0; k < d.samples.values().size(); ++k) {
        const double x = d.samples.values()[k];
        const double want = f ? x : static_cast<float>(Imath::half(static_cast<float>(x)));
        differ += back.samples.values()[k] != want;
      }
      if (exr_compression_is_lossy(name, f)) {
        EXPECT_GT(differ, 0u) << name << (f ? " float" : " half");
      } else {
        EXPECT_EQ(differ, 0u) << name << (f ? " float" : " half");
      }
    }
}

TEST(Exr, OwnGridWhenAltasLayoutDoesNotFitAndExactPositionsAnyway) {
  // A grid of 0.1-steps from 0.05: not ALTA's layout of STARK_2D at any
  // size, and positions no formula of the layout gives to the bit.
  Dataset d;
  d.header.parametrization = P::kStark2d;
  d.header.dim_in = 2;
  d.header.dim_out = 1;
  d.samples.reset(2, 1, false);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const double x[2] = {0.05 + 0.1 * i, 0.2 + 0.03 * j}, v = i + 10 * j;
      d.samples.push_back(x, &v);
    }
  ExrWriteSummary s;
  const std::string image = write_image(d, float_pixels(), &s);
  EXPECT_FALSE(s.alta_layout);
  EXPECT_EQ(s.layout.width, 4);
  EXPECT_EQ(s.layout.height, 3);
  EXPECT_NEAR(s.layout.min[0], 0.0, 1e-15);
  EXPECT_NEAR(s.layout.max[1], 0.275, 1e-15);
  const auto back = read_image(image);
  EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
  EXPECT_EQ(back.samples.values(), d.samples.values());
  // Any order of samples, the same image.
  Dataset r = d;
  r.samples.clear();
  for (std::size_t k = d.samples.size(); k-- > 0;)
    r.samples.push_back(d.samples.view().input(k), d.samples.view().value(k));
  EXPECT_EQ(write_image(r, float_pixels()), image);
}

TEST(Exr, SubGridOfAltasLayoutIsItsOwnGrid) {
  // The left half of ALTA's 8 x 4 layout: the samples' own 4 x 4 grid.
  const Dataset full =
      grid(default_image_layout(P::kCosThTd, 8, 4), param::OutputKind::kRgb, 3, float_value);
  Dataset half = full;
  half.samples.clear();
  for (std::size_t k = 0; k < full.samples.size(); ++k)
    if (k % 8 < 4)
      half.samples.push_back(full.samples.view().input(k), full.samples.view().value(k));
  ExrWriteSummary s;
  const auto back = read_image(write_image(half, float_pixels(), &s));
  EXPECT_FALSE(s.alta_layout);
  EXPECT_EQ(s.layout.width, 4);
  EXPECT_EQ(back.samples.inputs(), half.samples.inputs());
}

TEST(Exr, MissingPixelsAreNamedOrFilled) {
  const ImageLayout l = default_image_layout(P::kStark2d, 16, 16);
  const Dataset all = grid(l, param::OutputKind::kRgb, 3, float_value);
  // The pixels outside the quarter disk dropped, as alta-read-exr does.
  Dataset d = all;
  d.samples.clear();
  std::size_t outside = 0;
  for (std::size_t k = 0; k < all.samples.size(); ++k) {
    const double* x = all.samples.view().input(k);
    if (in_parametrization_range(P::kStark2d, {x[0], x[1]}))
      d.samples.push_back(x, all.samples.view().value(k));
    else
      ++outside;
  }
  const std::string e = error_of([&] { write_image(d); });
  // Row 4 is the first to reach beyond the disk: (15.5/16)^2 + (4.5/16)^2 > 1.
  EXPECT_NE(e.find("pixel (15, 4) (at 0.96875, 0.28125) of the 16 x 16 image (ALTA's layout of "
                   "STARK_2D) has no sample; it is outside STARK_2D's range"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("fill"), std::string::npos) << e;
  ExrWriteOptions o = float_pixels();
  o.fill = -1;
  ExrWriteSummary s;
  const std::string image = write_image(d, o, &s);
  EXPECT_EQ(s.filled, outside);
  EXPECT_TRUE(s.alta_layout);
  ExrReadSummary rs;
  const auto back = read_image(image, keeping_all(), &rs);
  EXPECT_EQ(rs.dropped_filled, outside);
  EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
  EXPECT_EQ(back.samples.values(), d.samples.values());
  // Other readers see the fill value and an alpha of 0 there.
  TempFile f("filled.exr");
  f.write(image);
  const auto rgba = test::exr::read_rgba(f.path());
  EXPECT_EQ(float(rgba.at(15, 0).r), -1.0f);
  EXPECT_EQ(float(rgba.at(15, 0).a), 0.0f);
  EXPECT_EQ(float(rgba.at(0, 0).a), 1.0f);
}

TEST(Exr, SamplesOffTheGridOrOnOnePixelAreNamed) {
  const ImageLayout l = default_image_layout(P::kRusinThTd, 6, 6);
  Dataset d = grid(l, param::OutputKind::kLuminance, 1, float_value);
  d.samples.inputs()[2 * 9] += 0.3 * (std::numbers::pi / 2) / 6;  // sample 10, x0 by 0.3 pixel
  std::string e = error_of([&] { write_image(d); });
  EXPECT_NE(e.find("sample 10 (at "), std::string::npos) << e;
  EXPECT_NE(e.find("is not on the grid of the others"), std::string::npos) << e;
  EXPECT_NE(e.find("its x0 lies 0.3 of a pixel from the nearest centre"), std::string::npos) << e;
  d = grid(l, param::OutputKind::kLuminance, 1, float_value);
  d.samples.inputs()[2 * 20] = d.samples.inputs()[2 * 19];  // sample 21 onto sample 20
  e = error_of([&] { write_image(d); });
  EXPECT_NE(e.find("sample 20 (at "), std::string::npos) << e;
  EXPECT_NE(e.find("and sample 21"), std::string::npos) << e;
  EXPECT_NE(e.find("are on the same pixel (1, 3)"), std::string::npos) << e;
  // A millionth of a pixel off is on it, and comes back on it.
  d = grid(l, param::OutputKind::kLuminance, 1, float_value);
  const double moved = d.samples.inputs()[2 * 9] += 1e-9;
  ExrWriteSummary s;
  const auto back = read_image(write_image(d, float_pixels(), &s));
  EXPECT_EQ(s.moved, 1u);
  EXPECT_FALSE(s.axes_recorded);
  // The column's first sample (sample 4) sets its position.
  EXPECT_EQ(back.samples.inputs()[2 * 9], d.samples.inputs()[2 * 3]);
  EXPECT_NE(back.samples.inputs()[2 * 9], moved);
}

TEST(Exr, WriterRefusesWhatAnImageCannotHold) {
  const ImageLayout l = default_image_layout(P::kStark2d, 2, 2);
  Dataset d = grid(l, param::OutputKind::kRgb, 3, float_value);
  Dataset three = d;
  three.header.parametrization = P::kRusinThTdPd;
  three.header.dim_in = 3;
  EXPECT_NE(error_of([&] { write_image(three); }).find("has 3 (RUSIN_TH_TD_PD)"),
            std::string::npos);
  Dataset unknown = d;
  unknown.header.parametrization = P::kUnknownInput;
  EXPECT_NE(error_of([&] { write_image(unknown); }).find("UNKNOWN_INPUT"), std::string::npos);
  ExrWriteOptions o;
  o.parametrization = P::kStark2d;
  const auto back = read_image(write_image(unknown, o));
  EXPECT_EQ(back.header.parametrization, P::kStark2d);
  o.parametrization = P::kNeumann2d;
  EXPECT_NE(error_of([&] { write_image(d, o); }).find("the data is in STARK_2D, not NEUMANN_2D"),
            std::string::npos);
  Dataset bounds = d;
  bounds.header.confidence = stream::Confidence::kSymmetric;
  EXPECT_NE(error_of([&] {
              TempFile out;
              ExrWriter w(out.open_for_writing(), out.path());
              w.begin(bounds.header);
            }).find("drop_bounds"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              TempFile out;
              ExrWriter w(out.open_for_writing(), out.path());
              w.begin(d.header);
              w.begin(d.header);
            }).find("more than one dataset"),
            std::string::npos);
  ExrWriteOptions bad;
  bad.compression = "lzw";
  EXPECT_THROW(bad.validate(), UsageError);
  Dataset twice = grid(l, param::OutputKind::kSpectral, 2, float_value);
  twice.header.wavelengths = {500, 500};
  EXPECT_NE(error_of([&] { write_image(twice); }).find("500 nm twice"), std::string::npos);
}

TEST(Exr, DropsBoundsWhenAsked) {
  const ImageLayout l = default_image_layout(P::kStark2d, 2, 1);
  Dataset d;
  d.header.parametrization = P::kStark2d;
  d.header.dim_in = 2;
  d.header.dim_out = 1;
  d.header.confidence = stream::Confidence::kAsymmetric;
  d.samples.reset(2, 1, true);
  for (int i = 0; i < 2; ++i) {
    const auto x = pixel_position(l, i, 0);
    const double v = i, lo = i - 0.5, hi = i + 0.5;
    d.samples.push_back(x.data(), &v, &lo, &hi);
  }
  TempFile out;
  const int fd = out.open_for_writing();
  ExrWriteOptions o;
  o.drop_bounds = true;
  ExrWriter w(fd, out.path(), o);
  w.begin(d.header);
  w.append(d.samples.view());
  w.finish();
  w.write();
  ::close(fd);
  EXPECT_TRUE(w.summary().bounds_dropped);
  const auto back = read_image(out.read());
  EXPECT_FALSE(back.header.has_bounds());
  EXPECT_EQ(back.samples.values(), (alta::stream::SampleArray{0, 1}));
}

// --- images of other programs ----------------------------------------------

TEST(Exr, ForeignImageReadsInAltasLayout) {
  TempFile f("foreign.exr");
  // 4 x 4 RGBA halves, file row y at the top: data row 3 - y.
  test::exr::write_flat(
      f.path(), 4, 4, {{"R"}, {"G"}, {"B"}, {"A"}},
      [](int x, int y, int c) { return c == 3 ? 1.0f : x + 4 * y + 0.25f * c; },
      Imf::PIZ_COMPRESSION);
  SampleCollector c;
  ExrReadSummary s = read_exr(f.path(), c);
  const auto& d = c.datasets().at(0);
  EXPECT_FALSE(s.alta_image);
  EXPECT_EQ(s.channels, "R, G, B");
  EXPECT_EQ(d.header.parametrization, P::kStark2d);
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kRgb);
  EXPECT_EQ(d.header.sample_count, std::optional<std::uint64_t>(s.kept));
  // (3.5/4)^2 + (j + 0.5)^2/16 > 1 for j >= 2; (2.5/4)^2 + (3.5/4)^2 > 1.
  EXPECT_EQ(s.dropped_invalid, 3u);
  EXPECT_EQ(s.kept, 13u);
  // The first sample is the bottom-left pixel, file row 3.
  EXPECT_EQ(d.samples.inputs()[0], 0.125);
  EXPECT_EQ(d.samples.inputs()[1], 0.125);
  EXPECT_EQ(d.samples.values()[0], 12.0);
  EXPECT_EQ(d.samples.values()[2], 12.5);
  ExrReadOptions o = keeping_all();
  o.parametrization = P::kRusinThTd;
  SampleCollector all;
  s = read_exr(f.path(), all, o);
  EXPECT_EQ(s.kept, 16u);
  EXPECT_EQ(all.datasets().at(0).samples.inputs()[0], 0.5 * (std::numbers::pi / 2) / 4);
  o.min = std::array<double, 2>{-1, -1};
  o.max = std::array<double, 2>{1, 3};
  SampleCollector ranged;
  read_exr(f.path(), ranged, o);
  EXPECT_EQ(ranged.datasets().at(0).samples.inputs()[0], -0.75);
  EXPECT_EQ(ranged.datasets().at(0).samples.inputs()[1], -0.5);
}

TEST(Exr, ForeignChannels) {
  TempFile f("y.exr");
  test::exr::write_flat(f.path(), 2, 2, {{"Y", Imf::FLOAT}},
                        [](int x, int y, int) { return x + 2.0f * y; });
  SampleCollector c;
  read_exr(f.path(), c, keeping_all());
  EXPECT_EQ(c.datasets().at(0).header.output_kind, param::OutputKind::kLuminance);
  EXPECT_EQ(c.datasets().at(0).samples.values(), (alta::stream::SampleArray{2, 3, 0, 1}));

  // Fichet et al.'s spectral layout, with an RGB preview beside it.
  test::exr::write_flat(f.path(), 1, 1,
                        {{"R"}, {"G"}, {"B"}, {"T.400nm"}, {"T.0,55um"}, {"S0.700nm"}},
                        [](int, int, int c) { return float(c); });
  SampleCollector s;
  read_exr(f.path(), s);
  const auto& d = s.datasets().at(0);
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kSpectral);
  EXPECT_EQ(d.header.wavelengths, (std::vector<double>{400, 550}));
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{3, 4}));

  test::exr::write_flat(f.path(), 1, 1, {{"Z"}, {"depth"}}, [](int, int, int) { return 1.0f; });
  const std::string e = error_of([&] {
    SampleCollector n;
    read_exr(f.path(), n);
  });
  EXPECT_NE(e.find("has none of the channels alta reads"), std::string::npos) << e;
  EXPECT_NE(e.find("it has Z, depth"), std::string::npos) << e;
}

TEST(Exr, TiledImagesReadAsScanLines) {
  TempFile a("scan.exr"), b("tiled.exr");
  const auto value = [](int x, int y, int c) { return 0.5f * x - y + 0.125f * c; };
  test::exr::write_flat(a.path(), 5, 3, {{"R"}, {"G"}, {"B"}}, value);
  test::exr::write_flat(b.path(), 5, 3, {{"R"}, {"G"}, {"B"}}, value, Imf::ZIP_COMPRESSION, true);
  SampleCollector sa, sb;
  read_exr(a.path(), sa, keeping_all());
  read_exr(b.path(), sb, keeping_all());
  EXPECT_EQ(sa.datasets().at(0).samples.values(), sb.datasets().at(0).samples.values());
  EXPECT_EQ(sa.datasets().at(0).samples.inputs(), sb.datasets().at(0).samples.inputs());
}

TEST(Exr, HugeTilesInATinyFileCostNothing) {
  // OpenEXR decodes a tile into a buffer of a whole tile: a 4 x 4 image of
  // tiles 9730 x 20736 pixels made it allocate 1.2 GB (found by the fuzz
  // target).
  TempFile f("tiles.exr");
  const auto value = [](int x, int y, int c) { return 0.5f * x - y + 0.125f * c; };
  test::exr::write_flat(f.path(), 4, 4, {{"R"}, {"G"}, {"B"}}, value, Imf::NO_COMPRESSION, true);
  std::string image = f.read();
  const std::string key = std::string("tiles") + '\0' + "tiledesc" + '\0';
  const std::size_t at = image.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t tiles[2] = {9730, 20736};
  std::memcpy(image.data() + at + key.size() + 4, tiles, sizeof tiles);
  f.write(image);
  SampleCollector c;
  EXPECT_NE(error_of([&] {
              read_exr(f.path(), c);
            }).find("its tiles of 9730 x 20736 pixels would take 1210567680 bytes each"),
            std::string::npos);
}

TEST(Exr, DeepAndMultiPartFilesAreRefused) {
  TempFile f("x.exr");
  test::exr::write_deep(f.path());
  SampleCollector c;
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); }).find("holds deep data"), std::string::npos);
  test::exr::write_multipart(f.path());
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); }).find("multi-part"), std::string::npos);
}

TEST(Exr, NonFinitePixelsAreNamedUnlessDropped) {
  TempFile f("nan.exr");
  test::exr::write_flat(f.path(), 4, 4, {{"Y", Imf::FLOAT}}, [](int x, int y, int) {
    return x == 3 && y == 0 ? INFINITY : (x == 1 && y == 2 ? NAN : 1.0f);
  });
  SampleCollector c;
  // Pixel (3, 3) is outside STARK_2D's range: dropped before it is read.
  std::string e = error_of([&] { read_exr(f.path(), c); });
  EXPECT_NE(e.find("pixel (1, 1) at (0.375, 0.375) holds nan in channel Y"), std::string::npos)
      << e;
}

// --- hostile files ------------------------------------------------------------

std::string small_image() {
  const ImageLayout l = default_image_layout(P::kStark2d, 6, 5);
  return write_image(grid(l, param::OutputKind::kRgb, 3, float_value));
}

// Reading either succeeds or fails with an alta::Error: nothing else
// escapes (OpenEXR's exceptions, a crash, an abort).
void expect_read_or_alta_error(const std::string& bytes, const std::string& what) {
  TempFile f("hostile.exr");
  f.write(bytes);
  SampleCollector c;
  try {
    read_exr(f.path(), c, keeping_all());
  } catch (const Error& e) {
    std::string m = e.what();
    // The file's name is the test's, not OpenEXR's words: a temporary
    // directory's random letters may well spell "Imf".
    for (auto at = m.find(f.path()); at != std::string::npos; at = m.find(f.path()))
      m.replace(at, f.path().size(), "FILE");
    EXPECT_EQ(m.find('\n'), std::string::npos) << what << ": " << m;
    EXPECT_EQ(m.find("Imf"), std::string::npos) << what << ": " << m;
    EXPECT_EQ(m.find("Iex"), std::string::npos) << what << ": " << m;
    EXPECT_EQ(e.code(), ExitCode::kDataError) << what << ": " << m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << e.what();
  }
}

TEST(Exr, TruncatedFilesFailInAltasWords) {
  const std::string image = small_image();
  for (std::size_t n = 0; n < image.size(); ++n) {
    TempFile f("cut.exr");
    f.write(image.substr(0, n));
    SampleCollector c;
    const std::string e = error_of([&] { read_exr(f.path(), c); });
    EXPECT_NE(e, "(no error)") << n;
    if (n >= 4) {
      EXPECT_TRUE(e.find("truncated") != std::string::npos ||
                  e.find("corrupt") != std::string::npos)
          << n << ": " << e;
    }
  }
}

TEST(Exr, CorruptedBytesFailInAltasWords) {
  const std::string image = small_image();
  for (std::size_t k = 0; k < image.size(); ++k)
    for (unsigned char x : {0xffu, 0x01u, 0x80u}) {
      std::string b = image;
      b[k] = static_cast<char>(b[k] ^ x);
      expect_read_or_alta_error(b, "byte " + std::to_string(k));
    }
}

TEST(Exr, HugeDataWindowInATinyFileCostsNothing) {
  std::string image = small_image();
  const std::size_t at = image.find("dataWindow");
  ASSERT_NE(at, std::string::npos);
  const std::size_t box = at + std::strlen("dataWindow") + 1 + std::strlen("box2i") + 1 + 4;
  const std::int32_t window[4] = {0, 0, 30000, 30000};
  std::memcpy(image.data() + box, window, sizeof window);
  TempFile f("huge.exr");
  f.write(image);
  SampleCollector c;
  const std::string e = error_of([&] { read_exr(f.path(), c); });
  EXPECT_NE(e.find("30001 x 30001 pixels"), std::string::npos) << e;
  const std::int32_t beyond[4] = {0, 0, 1 << 20, 1};
  std::memcpy(image.data() + box, beyond, sizeof beyond);
  f.write(image);
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); }).find("more than alta reads"),
            std::string::npos);
  // Within alta's limits, but more blocks than the file has room for.
  const std::int32_t large[4] = {0, 0, 3999, 3999};
  std::memcpy(image.data() + box, large, sizeof large);
  f.write(image);
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); }).find("offset table alone is longer"),
            std::string::npos);
  // One block of a row 65536 pixels wide, more than the file holds but
  // within what alta lets OpenEXR allocate: read or refused, nothing else.
  const std::int32_t wide[4] = {0, 0, 65535, 0};
  std::memcpy(image.data() + box, wide, sizeof wide);
  expect_read_or_alta_error(image, "a row 65536 pixels wide");
  // The same in an uncompressed image, whose lines OpenEXR 3.1 decodes past
  // the end of a buffer that holds the file's bytes in place (found by the
  // fuzz target): alta gives it its bytes to copy instead.
  ExrWriteOptions none;
  none.compression = "none";
  std::string raw = write_image(
      grid(default_image_layout(P::kStark2d, 4, 4), param::OutputKind::kRgb, 3, float_value), none);
  const std::size_t raw_box =
      raw.find("dataWindow") + std::strlen("dataWindow") + 1 + std::strlen("box2i") + 1 + 4;
  const std::int32_t wider[4] = {0, 0, 65283, 3};
  std::memcpy(raw.data() + raw_box, wider, sizeof wider);
  expect_read_or_alta_error(raw, "uncompressed lines 65284 pixels wide");
}

// An image whose attribute attr (of type type) holds extra bytes at the end
// of its value, its size grown to hold them.
std::string with_extra_bytes(std::string image, const std::string& attr, const std::string& type,
                             const std::string& extra) {
  const std::string key = attr + '\0' + type + '\0';
  const std::size_t at = image.find(key);
  if (at == std::string::npos) return "";
  const std::size_t size_at = at + key.size();
  std::int32_t size;
  std::memcpy(&size, image.data() + size_at, 4);
  image.insert(size_at + 4 + static_cast<std::size_t>(size), extra);
  size += static_cast<std::int32_t>(extra.size());
  std::memcpy(image.data() + size_at, &size, 4);
  return image;
}

TEST(Exr, AttributeValuesFillTheirSizeExactly) {
  // OpenEXR reads a channel list up to its empty name, whatever its size
  // says, and then the next attribute from there: bytes after the list
  // that look like an attribute of an unknown type and a size of 800 MB
  // made it allocate that much (found by the fuzz target).
  const std::string image = small_image();
  const std::string fake_attribute("\x7f\xfc\xda\0\0\x00\x00\x94\x2f", 9);
  const std::string chlist = with_extra_bytes(image, "channels", "chlist", fake_attribute);
  ASSERT_FALSE(chlist.empty());
  TempFile f("extra.exr");
  f.write(chlist);
  SampleCollector c;
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); })
                .find("is a corrupt OpenEXR image: attribute channels (chlist) does not fill its "
                      "size of "),
            std::string::npos);
  // Values of a fixed size, and string vectors, likewise.
  f.write(with_extra_bytes(image, "displayWindow", "box2i", std::string(4, '\0')));
  EXPECT_NE(error_of([&] {
              read_exr(f.path(), c);
            }).find("attribute displayWindow (box2i) does not fill its size of 20 bytes"),
            std::string::npos);
  f.write(with_extra_bytes(image, "alta.channels", "stringvector", std::string("\x05\0\0\0R", 5)));
  EXPECT_NE(error_of([&] {
              read_exr(f.path(), c);
            }).find("attribute alta.channels (stringvector) does not fill its size"),
            std::string::npos);
  expect_read_or_alta_error(chlist, "a channel list followed by an attribute's bytes");
}

TEST(Exr, NotAnImage) {
  TempFile f("x");
  f.write("#DIM 2 1\n0 0 1\n");
  SampleCollector c;
  EXPECT_NE(error_of([&] {
              read_exr(f.path(), c);
            }).find("is not an OpenEXR image: it looks like ALTA text"),
            std::string::npos);
  f.write("");
  EXPECT_NE(error_of([&] { read_exr(f.path(), c); }).find("empty"), std::string::npos);
}

// --- ALTA's data-example-01.exr -----------------------------------------------

std::string shared_example() { return std::string(ALTA_SHARED_DATA) + "/alta/data-example-01.exr"; }

TEST(Exr, AltasDataExampleReadsAsAltaReadsIt) {
  if (!std::filesystem::exists(shared_example())) GTEST_SKIP() << "no shared data";
  SampleCollector c;
  const auto s = read_exr(shared_example(), c);
  EXPECT_EQ(s.pixels, 262144u);
  EXPECT_EQ(s.dropped_invalid, 56246u);
  EXPECT_EQ(s.kept, 262144u - 56246u);
  SampleCollector all;
  read_exr(shared_example(), all, keeping_all());
  const auto& d = all.datasets().at(0);
  ASSERT_EQ(d.samples.size(), 262144u);
  // Every pixel against OpenEXR's RGBA interface, at ALTA's position:
  // sample id = i + 512 j holds file row 511 - j.
  const auto rgba = test::exr::read_rgba(shared_example());
  ASSERT_EQ(rgba.width, 512);
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i) {
      const std::size_t id = static_cast<std::size_t>(i) + 512 * j;
      ASSERT_EQ(d.samples.inputs()[2 * id], (i + 0.5) * (1.0 - 0.0) / 512 + 0.0);
      ASSERT_EQ(d.samples.inputs()[2 * id + 1], (j + 0.5) * (1.0 - 0.0) / 512 + 0.0);
      const Imf::Rgba& p = rgba.at(i, 511 - j);
      ASSERT_EQ(d.samples.values()[3 * id], float(p.r));
      ASSERT_EQ(d.samples.values()[3 * id + 1], float(p.g));
      ASSERT_EQ(d.samples.values()[3 * id + 2], float(p.b));
    }
  // Written back in half pixels: the same halves.
  SampleCollector::Dataset copy = d;
  const std::string image = write_image({copy.header, copy.samples});
  TempFile f("back.exr");
  f.write(image);
  const auto again = test::exr::read_rgba(f.path());
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      ASSERT_EQ(again.at(x, y).r.bits(), rgba.at(x, y).r.bits());
      ASSERT_EQ(again.at(x, y).g.bits(), rgba.at(x, y).g.bits());
      ASSERT_EQ(again.at(x, y).b.bits(), rgba.at(x, y).b.bits());
    }
}

}  // namespace
}  // namespace alta::io
