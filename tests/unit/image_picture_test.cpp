// Pictures of values (alta/image/picture.h): each mode's pixels worked out
// from the definitions (sRGB's curve, the maps' published colours), the
// layout of the data and its colour bar, and the options refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alta/error.h"
#include "alta/image/picture.h"

namespace alta::image {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// A W x H image of one channel, values given top row first as one reads
// them; row 0 of the data is the bottom row.
ValueImage gray(int w, int h, std::vector<double> top_first) {
  ValueImage im{w, h, 1, std::vector<double>(top_first.size())};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) im.values[j * w + i] = top_first[(h - 1 - j) * w + i];
  return im;
}

ValueImage rgb(int w, int h, std::vector<double> top_first) {
  ValueImage im{w, h, 3, std::vector<double>(top_first.size())};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      for (int c = 0; c < 3; ++c)
        im.values[(j * w + i) * 3 + c] = top_first[((h - 1 - j) * w + i) * 3 + c];
  return im;
}

Rgba8 grey(int v) {
  const auto c = static_cast<std::uint8_t>(v);
  return {c, c, c, 255};
}

PictureOptions plain(PictureMode mode) {
  PictureOptions o;
  o.mode = mode;
  o.scale = 1;
  o.color_bar = false;
  return o;
}

TEST(Picture, PreviewClampsLinearValuesThroughSrgb) {
  // Top row: 0.5, 1; bottom row (data row 0): 0, 2 (clamped to white).
  const auto im = rgb(2, 2, {0.5, 0.5, 0.5, 1, 0.18, 0, 0, 0, 0, 2, 2, 2});
  const Picture p = render_picture(im, plain(PictureMode::kPreview));
  ASSERT_EQ(p.raster.width(), 2);
  ASSERT_EQ(p.raster.height(), 2);
  EXPECT_EQ(p.raster.at(0, 0), grey(188));                  // 0.5: 0.7354 of 255
  EXPECT_EQ(p.raster.at(1, 0), (Rgba8{255, 118, 0, 255}));  // 1, 0.18, 0
  EXPECT_EQ(p.raster.at(0, 1), grey(0));
  EXPECT_EQ(p.raster.at(1, 1), grey(255));
  EXPECT_EQ(p.above, 3u);
  EXPECT_EQ(p.below, 0u);
  EXPECT_EQ(p.scale.lo, 0);
  EXPECT_EQ(p.scale.hi, 1);
  EXPECT_TRUE(p.raster.opaque());
}

TEST(Picture, ExposureInStops) {
  auto o = plain(PictureMode::kPreview);
  o.exposure = 1;
  const Picture p = render_picture(rgb(1, 1, {0.25, 0.09, 0.5}), o);
  EXPECT_EQ(p.raster.at(0, 0), (Rgba8{188, 118, 255, 255}));
  o.exposure = -2;
  EXPECT_EQ(render_picture(rgb(1, 1, {2, 2, 2}), o).raster.at(0, 0), grey(188));
}

TEST(Picture, LogPreviewPlacesLuminanceKeepingTheColour) {
  // Luminances 1e-4 .. 1 over 3 decades: the bottom is 1e-3, so 1e-4 and
  // 0 are black, a grey of 0.01 a third of the way (light 1/3).
  auto o = plain(PictureMode::kPreview);
  o.log = true;
  const double r = 0.1, g = 0.05, b = 0.2;  // Y = 0.07146
  const auto im = rgb(3, 2,
                      {1e-4, 1e-4, 1e-4, 0.01, 0.01, 0.01, 0, 0, 0,  // top row
                       1, 1, 1, r, g, b, 0.1, 0.1, 0.1});
  const Picture p = render_picture(im, o);
  EXPECT_EQ(p.scale.hi, 1);
  EXPECT_DOUBLE_EQ(p.scale.lo, 1e-3);
  EXPECT_EQ(p.raster.at(0, 0), grey(0));
  EXPECT_EQ(p.raster.at(1, 0), grey(to_8bit(srgb_encode(1.0 / 3))));
  EXPECT_EQ(to_8bit(srgb_encode(1.0 / 3)), 156);  // 0.6122
  EXPECT_EQ(p.raster.at(2, 0), grey(0));
  EXPECT_EQ(p.raster.at(0, 1), grey(255));
  EXPECT_EQ(p.raster.at(2, 1), grey(to_8bit(srgb_encode(2.0 / 3))));
  // The colour: each channel times t / Y, t = 1 + log10(Y) / 3.
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b, t = 1 + std::log10(y) / 3;
  const auto c = [&](double v) { return to_8bit(srgb_encode(v * t / y)); };
  EXPECT_EQ(p.raster.at(1, 1), (Rgba8{c(r), c(g), c(b), 255}));
  EXPECT_EQ(p.below, 2u);  // 1e-4 and 0
  EXPECT_EQ(p.not_positive, 1u);
  o.decades = 4;
  EXPECT_DOUBLE_EQ(render_picture(im, o).scale.lo, 1e-4);
  // The least positive luminance when it is above the decades' bottom.
  EXPECT_EQ(render_picture(rgb(1, 2, {0.5, 0.5, 0.5, 0.25, 0.25, 0.25}), o).scale.lo, 0.25);
  // Exposure brightens: the scale stays the data's.
  o.decades.reset();
  o.exposure = std::log2(10);
  const Picture q = render_picture(im, o);
  EXPECT_EQ(q.scale.hi, 1);
  EXPECT_EQ(q.raster.at(1, 0), grey(to_8bit(srgb_encode(2.0 / 3))));
}

TEST(Picture, ColorMapOverTheDataRange) {
  const auto im = gray(3, 1, {2, 4, 6});
  auto o = plain(PictureMode::kColorMap);
  const Picture p = render_picture(im, o);
  EXPECT_EQ(p.scale.lo, 2);
  EXPECT_EQ(p.scale.hi, 6);
  EXPECT_EQ(p.raster.at(0, 0), (Rgba8{0x44, 0x01, 0x54, 255}));
  EXPECT_EQ(p.raster.at(1, 0), (Rgba8{0x21, 0x91, 0x8c, 255}));
  EXPECT_EQ(p.raster.at(2, 0), (Rgba8{0xfd, 0xe7, 0x25, 255}));
  o.color_map = ColorMap::kMagma;
  o.min = 0;
  o.max = 4;
  const Picture q = render_picture(im, o);
  EXPECT_EQ(q.raster.at(1, 0), (Rgba8{0xfc, 0xfd, 0xbf, 255}));
  EXPECT_EQ(q.raster.at(2, 0), (Rgba8{0xfc, 0xfd, 0xbf, 255}));
  EXPECT_EQ(q.above, 1u);
}

TEST(Picture, DivergingIsSymmetricAboutZero) {
  const auto im = gray(3, 1, {-1, 0, 2});
  auto o = plain(PictureMode::kColorMap);
  o.color_map = ColorMap::kDiverging;
  const Picture p = render_picture(im, o);
  EXPECT_EQ(p.scale.lo, -2);
  EXPECT_EQ(p.scale.hi, 2);
  EXPECT_EQ(p.raster.at(1, 0), grey(221));
  EXPECT_EQ(p.raster.at(2, 0), (Rgba8{180, 4, 38, 255}));
  EXPECT_EQ(p.raster.at(0, 0), map_color(ColorMap::kDiverging, 0.25));
  o.max = 4;
  EXPECT_EQ(render_picture(im, o).scale.lo, -4);
  o.max.reset();
  o.min = -0.5;
  EXPECT_EQ(render_picture(im, o).scale.hi, 0.5);
  // Every value 0: all neutral.
  o.min.reset();
  EXPECT_EQ(render_picture(gray(1, 1, {0}), o).raster.at(0, 0), grey(221));
}

TEST(Picture, PixelsWithoutASampleAreTheBackground) {
  const auto im = gray(2, 1, {kNone, 3});
  auto o = plain(PictureMode::kColorMap);
  o.background = {10, 20, 30, 255};
  Picture p = render_picture(im, o);
  EXPECT_EQ(p.raster.at(0, 0), (Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(p.empty, 1u);
  EXPECT_TRUE(p.raster.opaque());
  o.transparent = true;
  p = render_picture(im, o);
  EXPECT_EQ(p.raster.at(0, 0), (Rgba8{10, 20, 30, 0}));
  EXPECT_EQ(p.raster.at(1, 0).a, 255);
  EXPECT_FALSE(p.raster.opaque());
  EXPECT_THROW(render_picture(gray(1, 1, {kNone}), o), DataError);
}

TEST(Picture, EachDataPixelIsASquare) {
  auto o = plain(PictureMode::kColorMap);
  o.scale = 4;
  const Picture p = render_picture(gray(2, 3, {0, 1, 2, 3, 4, 5}), o);
  ASSERT_EQ(p.raster.width(), 8);
  ASSERT_EQ(p.raster.height(), 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(p.raster.at(x, y), map_color(ColorMap::kViridis, (y / 4 * 2 + x / 4) / 5.0))
          << x << ", " << y;
  o.scale = 0;  // automatic: the longer side reaches 256
  EXPECT_EQ(render_picture(gray(2, 3, {0, 1, 2, 3, 4, 5}), o).scale_factor, 86);
  EXPECT_EQ(render_picture(gray(90, 90, std::vector<double>(8100, 1)), o).scale_factor, 3);
  EXPECT_EQ(render_picture(gray(512, 1, std::vector<double>(512, 1)), o).scale_factor, 1);
}

TEST(Picture, ColorBarBesideTheData) {
  // A 90 x 90 slice at 4 x 4: the data, then the bar from the scale's top
  // (the map's end) down to its bottom, on the background.
  std::vector<double> v(90 * 90);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<double>(k % 90);
  auto o = plain(PictureMode::kColorMap);
  o.scale = 4;
  o.color_bar = true;
  const Picture p = render_picture(gray(90, 90, v), o);
  ASSERT_TRUE(p.color_bar);
  EXPECT_GT(p.raster.width(), 360 + 40);
  EXPECT_GT(p.raster.height(), 360);
  EXPECT_EQ(p.raster.at(0, 0), o.background);
  // The data's top-left pixel: column 0 (value 0) of the top row.
  EXPECT_EQ(p.raster.at(p.data_x, p.data_y), map_color(ColorMap::kViridis, 0));
  EXPECT_EQ(p.raster.at(p.data_x + 359, p.data_y + 359), map_color(ColorMap::kViridis, 1));
  EXPECT_EQ(p.raster.at(p.data_x - 1, p.data_y), o.background);
  // Find the bar: the first column right of the data holding the map's top.
  int bar = -1;
  for (int x = p.data_x + 360; x < p.raster.width() && bar < 0; ++x)
    if (p.raster.at(x, p.data_y) == map_color(ColorMap::kViridis, 1)) bar = x;
  ASSERT_GE(bar, 0);
  EXPECT_EQ(p.raster.at(bar, p.data_y + 359), map_color(ColorMap::kViridis, 0));
  EXPECT_EQ(p.raster.at(bar, p.data_y + 180), map_color(ColorMap::kViridis, 1 - 180 / 359.0));
  // Labels in black ink on the grey, right of the bar.
  int ink = 0;
  for (int y = 0; y < p.raster.height(); ++y)
    for (int x = bar + 20; x < p.raster.width(); ++x) ink += p.raster.at(x, y) == grey(0);
  EXPECT_GT(ink, 50);
  // A preview has none unless asked; a colour map has one unless told.
  PictureOptions d;
  EXPECT_FALSE(d.wants_color_bar());
  d.mode = PictureMode::kColorMap;
  EXPECT_TRUE(d.wants_color_bar());
}

TEST(Picture, TinyDataGetsABarItsLabelsFit) {
  auto o = plain(PictureMode::kColorMap);
  o.color_bar = true;
  const Picture p = render_picture(gray(2, 2, {0, 1, 2, 3}), o);
  EXPECT_GE(p.raster.height(), 70);
  EXPECT_EQ(p.raster.at(p.data_x, p.data_y + 1), map_color(ColorMap::kViridis, 2 / 3.0));
}

TEST(Picture, OptionsRefused) {
  const auto im = gray(2, 1, {1, 2});
  const auto refused = [&](PictureOptions o, const std::string& words) {
    try {
      render_picture(im, o);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto o = plain(PictureMode::kColorMap);
  o.min = 3;
  o.max = 1;
  refused(o, "min must be below max: 3 is not below 1");
  o = plain(PictureMode::kColorMap);
  o.exposure = 1;
  refused(o, "exposure applies to previews");
  o = plain(PictureMode::kColorMap);
  o.color_map = ColorMap::kDiverging;
  o.log = true;
  refused(o, "diverging");
  o = plain(PictureMode::kColorMap);
  o.decades = 2;
  refused(o, "decades sets the depth of a logarithmic scale: it needs log");
  o.log = true;
  o.min = 1;
  refused(o, "both set the bottom");
  o.min.reset();
  o.decades = 0;
  refused(o, "decades must be above 0");
  o = plain(PictureMode::kColorMap);
  o.log = true;
  o.min = 0;
  refused(o, "starts above 0, not at 0");
  o = plain(PictureMode::kColorMap);
  o.max = std::numeric_limits<double>::infinity();
  refused(o, "max must be a finite number, not inf");
  o = plain(PictureMode::kColorMap);
  o.scale = -1;
  refused(o, "scale must be 1 to 32768");
}

TEST(Picture, DataThatLeavesNoScale) {
  auto o = plain(PictureMode::kColorMap);
  o.log = true;
  try {
    render_picture(gray(2, 1, {0, -1}), o);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no value is positive (the largest is 0)"),
              std::string::npos)
        << e.what();
  }
  o = plain(PictureMode::kColorMap);
  o.min = 5;
  try {
    render_picture(gray(2, 1, {1, 2}), o);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("from 5 (min) to 2 (max); the largest value is 2"),
              std::string::npos)
        << e.what();
  }
  o = plain(PictureMode::kColorMap);
  o.scale = 1 << 15;
  EXPECT_THROW(render_picture(gray(2, 1, {1, 2}), o), DataError);
}

}  // namespace
}  // namespace alta::image
