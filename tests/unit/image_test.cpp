// The image module's pieces: sRGB's curve, scales, colour maps, the font
// and the ticks of a colour bar.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "alta/image/color_map.h"
#include "alta/image/font.h"
#include "alta/image/raster.h"
#include "alta/image/ticks.h"
#include "alta/image/tone_map.h"

namespace alta::image {
namespace {

TEST(Srgb, TheStandardsCurveAtKnownPoints) {
  // IEC 61966-2-1: linear below 0.0031308 (slope 12.92), then the power.
  EXPECT_DOUBLE_EQ(srgb_encode(0.0031308), 12.92 * 0.0031308);  // 0.040449936
  EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-6);
  EXPECT_NEAR(srgb_encode(0.0031309), 0.04045, 1e-4);  // the power's side, as close
  EXPECT_DOUBLE_EQ(srgb_encode(0.001), 0.01292);
  EXPECT_NEAR(srgb_encode(0.5), 0.735357, 1e-6);
  EXPECT_NEAR(srgb_encode(0.18), 0.461356, 1e-6);  // 18% grey: code 118
  EXPECT_EQ(srgb_encode(1), 1);
  EXPECT_EQ(srgb_encode(0), 0);
  EXPECT_EQ(srgb_encode(-1), 0);
  EXPECT_EQ(srgb_encode(7), 1);
  EXPECT_EQ(srgb_encode(std::nan("")), 0);
  EXPECT_EQ(to_8bit(srgb_encode(0.5)), 188);
  EXPECT_EQ(to_8bit(srgb_encode(0.18)), 118);
  EXPECT_EQ(to_8bit(srgb_encode(1)), 255);
  EXPECT_EQ(to_8bit(srgb_encode(0.0031308)), 10);  // 10.31
  EXPECT_NEAR(srgb_decode(0.04045), 0.04045 / 12.92, 1e-15);
  for (double x : {0.0001, 0.002, 0.0031308, 0.01, 0.2, 0.5, 0.9})
    EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12 * std::max(1.0, x)) << x;
}

TEST(Srgb, EightBitsRoundToNearest) {
  EXPECT_EQ(to_8bit(0), 0);
  EXPECT_EQ(to_8bit(1), 255);
  EXPECT_EQ(to_8bit(0.5), 128);  // 127.5 rounds up
  EXPECT_EQ(to_8bit(0.4999 / 255), 0);
  EXPECT_EQ(to_8bit(0.5 / 255), 1);
  EXPECT_EQ(to_8bit(254.49 / 255), 254);
  EXPECT_EQ(to_8bit(254.5 / 255), 255);
  EXPECT_EQ(to_8bit(-3), 0);
  EXPECT_EQ(to_8bit(3), 255);
  EXPECT_EQ(to_8bit(std::nan("")), 0);
}

TEST(Scale, LinearAndLogarithmic) {
  const Scale lin{-1, 3, false};
  EXPECT_DOUBLE_EQ(lin.position(1), 0.5);
  EXPECT_EQ(lin.position(-5), 0);
  EXPECT_EQ(lin.position(9), 1);
  EXPECT_DOUBLE_EQ(lin.value_at(0.25), 0);
  const Scale log{0.001, 10, true};
  EXPECT_NEAR(log.position(0.1), 0.5, 1e-15);
  EXPECT_NEAR(log.position(1), 0.75, 1e-15);
  EXPECT_EQ(log.position(0), 0);
  EXPECT_EQ(log.position(-2), 0);
  EXPECT_EQ(log.position(1e6), 1);
  EXPECT_NEAR(log.value_at(0.5), 0.1, 1e-15);
  EXPECT_EQ(log.value_at(1), 10);
  // Far apart ends: logarithms of each, no overflow of their ratio.
  const Scale wide{1e-300, 1e300, true};
  EXPECT_NEAR(wide.position(1), 0.5, 1e-15);
  const Scale one{2, 2, false};
  EXPECT_EQ(one.position(2), 0.5);
  EXPECT_EQ(one.position(1), 0);
  EXPECT_EQ(one.position(3), 1);
  EXPECT_EQ(lin.position(std::nan("")), 0);
}

TEST(ColorMap, PublishedEnds) {
  EXPECT_EQ(map_color(ColorMap::kViridis, 0), (Rgba8{0x44, 0x01, 0x54, 255}));
  EXPECT_EQ(map_color(ColorMap::kViridis, 1), (Rgba8{0xfd, 0xe7, 0x25, 255}));
  EXPECT_EQ(map_color(ColorMap::kMagma, 0), (Rgba8{0x00, 0x00, 0x04, 255}));
  EXPECT_EQ(map_color(ColorMap::kMagma, 1), (Rgba8{0xfc, 0xfd, 0xbf, 255}));
  // matplotlib's viridis(0.5), entry 128: #21918c.
  EXPECT_EQ(map_color(ColorMap::kViridis, 0.5), (Rgba8{0x21, 0x91, 0x8c, 255}));
  // Bins of 1/256: entry 0 up to 1/256, entry 255 from 255/256 on.
  EXPECT_EQ(map_color(ColorMap::kViridis, 0.99 / 256), map_color(ColorMap::kViridis, 0));
  EXPECT_NE(map_color(ColorMap::kViridis, 1.01 / 256), map_color(ColorMap::kViridis, 0));
  EXPECT_EQ(map_color(ColorMap::kViridis, 255.01 / 256), map_color(ColorMap::kViridis, 1));
  EXPECT_EQ(map_color(ColorMap::kViridis, -1), map_color(ColorMap::kViridis, 0));
  EXPECT_EQ(map_color(ColorMap::kViridis, 2), map_color(ColorMap::kViridis, 1));
}

TEST(ColorMap, SequentialMapsGrowLighter) {
  // Perceptually uniform sequential maps: luminance rises along the map.
  for (ColorMap m : {ColorMap::kViridis, ColorMap::kMagma}) {
    double previous = -1;
    for (int i = 0; i < 256; ++i) {
      const Rgba8 c = map_color(m, (i + 0.5) / 256);
      const double y =
          luminance(srgb_decode(c.r / 255.0), srgb_decode(c.g / 255.0), srgb_decode(c.b / 255.0));
      EXPECT_GE(y, previous - 1e-3) << name(m) << " entry " << i;
      previous = y;
    }
  }
}

TEST(ColorMap, DivergingIsMorelandsCoolToWarm) {
  const auto at = [](double t) { return map_color(ColorMap::kDiverging, t); };
  EXPECT_EQ(at(0), (Rgba8{59, 76, 192, 255}));
  EXPECT_EQ(at(1), (Rgba8{180, 4, 38, 255}));
  // The middle, 0 of a symmetric range: a neutral grey.
  const Rgba8 mid = at(0.5);
  EXPECT_EQ(mid.r, mid.g);
  EXPECT_EQ(mid.g, mid.b);
  EXPECT_EQ(mid.r, 221);
  // Moreland's published table (CoolWarmFloat33, as matplotlib's _cm.py
  // carries it), times 255 and rounded: within one code.
  struct Want {
    double t;
    int r, g, b;
  };
  for (const Want& w :
       {Want{0.125, 98, 130, 234}, Want{0.25, 141, 176, 254}, Want{0.375, 184, 208, 249},
        Want{0.625, 245, 196, 173}, Want{0.75, 244, 154, 123}, Want{0.875, 222, 96, 77}}) {
    const Rgba8 c = at(w.t);
    EXPECT_NEAR(c.r, w.r, 1) << w.t;
    EXPECT_NEAR(c.g, w.g, 1) << w.t;
    EXPECT_NEAR(c.b, w.b, 1) << w.t;
  }
  // Cool below the middle, warm above.
  EXPECT_GT(at(0.3).b, at(0.3).r);
  EXPECT_GT(at(0.7).r, at(0.7).b);
}

TEST(ColorMap, Names) {
  EXPECT_EQ(color_map_names(), (std::vector<std::string_view>{"viridis", "magma", "diverging"}));
  for (auto n : color_map_names()) EXPECT_EQ(name(*parse_color_map(n)), n);
  EXPECT_FALSE(parse_color_map("jet"));
  EXPECT_TRUE(is_diverging(ColorMap::kDiverging));
  EXPECT_FALSE(is_diverging(ColorMap::kViridis));
}

// The glyph as text, one line per row: '#' for ink.
std::string rendered(const std::string& text, int scale) {
  Raster r(text_width(text, scale), kGlyphHeight * scale, {255, 255, 255, 255});
  draw_text(r, 0, 0, text, {0, 0, 0, 255}, scale);
  std::string s;
  for (int y = 0; y < r.height(); ++y) {
    for (int x = 0; x < r.width(); ++x) s += r.at(x, y).r == 0 ? '#' : '.';
    s += '\n';
  }
  return s;
}

TEST(Font, DrawsTheDigits) {
  EXPECT_EQ(rendered("1", 1),
            "..#..\n"
            ".##..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            ".###.\n");
  EXPECT_EQ(rendered("0", 1),
            ".###.\n"
            "#...#\n"
            "#..##\n"
            "#.#.#\n"
            "##..#\n"
            "#...#\n"
            ".###.\n");
  // Glyphs side by side, a column of space between.
  const std::string minus = rendered("-", 1), zero = rendered("0", 1), both = rendered("-0", 1);
  for (int row = 0; row < kGlyphHeight; ++row)
    EXPECT_EQ(both.substr(row * 12, 11), minus.substr(row * 6, 5) + "." + zero.substr(row * 6, 5));
  EXPECT_EQ(minus.substr(3 * 6, 5), "#####");
  EXPECT_EQ(text_width("-0", 1), 11);
  EXPECT_EQ(text_width("", 3), 0);
  EXPECT_EQ(text_width("1e-5", 2), (4 * 6 - 1) * 2);
  // Every character of a label has a glyph of its own, with ink, and no
  // two digits look alike.
  std::vector<std::string> seen;
  for (char c : std::string("0123456789.-+e")) {
    ASSERT_TRUE(glyph(c)) << c;
    const std::string g = rendered(std::string(1, c), 1);
    EXPECT_NE(g.find('#'), std::string::npos) << c;
    for (const auto& other : seen) EXPECT_NE(g, other) << c;
    seen.push_back(g);
  }
  EXPECT_FALSE(glyph('x'));
  EXPECT_TRUE(can_draw("-1.5e+3 "));
  EXPECT_FALSE(can_draw("1,5"));
  Raster r(10, 10);
  EXPECT_THROW(draw_text(r, 0, 0, "x", {}, 1), std::invalid_argument);
}

TEST(Font, ScalesPixelsToSquares) {
  const std::string one = rendered("7", 1), two = rendered("7", 2);
  std::vector<std::string> rows1, rows2;
  for (std::size_t a = 0, b; (b = one.find('\n', a)) != std::string::npos; a = b + 1)
    rows1.push_back(one.substr(a, b - a));
  for (std::size_t a = 0, b; (b = two.find('\n', a)) != std::string::npos; a = b + 1)
    rows2.push_back(two.substr(a, b - a));
  ASSERT_EQ(rows2.size(), 2 * rows1.size());
  for (std::size_t y = 0; y < rows2.size(); ++y)
    for (std::size_t x = 0; x < rows2[y].size(); ++x) EXPECT_EQ(rows2[y][x], rows1[y / 2][x / 2]);
}

TEST(Font, ClipsAtTheEdges) {
  Raster r(4, 4, {255, 255, 255, 255});
  draw_text(r, -3, -3, "8", {0, 0, 0, 255}, 1);
  draw_text(r, 2, 2, "8", {0, 0, 0, 255}, 1);
  EXPECT_EQ(r.at(0, 0), (Rgba8{0, 0, 0, 255}));        // the first 8's middle bar, (3, 3)
  EXPECT_EQ(r.at(3, 2), (Rgba8{0, 0, 0, 255}));        // the second 8's top bar, (1, 0)
  EXPECT_EQ(r.at(2, 2), (Rgba8{255, 255, 255, 255}));  // its corner, (0, 0)
}

TEST(Labels, ShortAndInTheFont) {
  EXPECT_EQ(format_label(0, 3), "0");
  EXPECT_EQ(format_label(-0.0, 3), "0");
  EXPECT_EQ(format_label(0.25, 3), "0.25");
  EXPECT_EQ(format_label(1.86069024, 3), "1.86");
  EXPECT_EQ(format_label(-3, 3), "-3");
  EXPECT_EQ(format_label(1234.6, 3), "1235");  // fixed up to 10000: no digits lost
  EXPECT_EQ(format_label(0.000523808936, 3), "5.24e-4");
  EXPECT_EQ(format_label(1e-5, 1), "1e-5");
  EXPECT_EQ(format_label(25000, 2), "2.5e4");
  EXPECT_EQ(format_label(1e300, 3), "1e300");
  EXPECT_EQ(format_label(0.001, 1), "0.001");
  EXPECT_EQ(format_label(0.3, 1), "0.3");
  for (double v : {1.23e-7, -4.5e12, 0.07, 99999.0}) EXPECT_TRUE(can_draw(format_label(v, 3))) << v;
}

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> out;
  for (const Tick& t : ticks) out.push_back(t.label);
  return out;
}

TEST(Ticks, LinearRoundSteps) {
  using L = std::vector<std::string>;
  EXPECT_EQ(labels(choose_ticks({0, 1, false}, 6, 0.05)),
            (L{"0", "0.2", "0.4", "0.6", "0.8", "1"}));
  EXPECT_EQ(labels(choose_ticks({0, 1, false}, 4, 0.05)), (L{"0", "0.5", "1"}));
  // The ends as the data has them, round values between, none too close
  // to an end: 0.00052 .. 1.86 in steps of 0.5.
  EXPECT_EQ(labels(choose_ticks({0.000523808936, 1.86069024, false}, 6, 0.1)),
            (L{"5.24e-4", "0.5", "1", "1.5", "1.86"}));
  EXPECT_EQ(labels(choose_ticks({0.000523808936, 1.86069024, false}, 6, 0.2)),
            (L{"5.24e-4", "0.5", "1", "1.86"}));
  // Symmetric about 0, as a diverging map's range is.
  EXPECT_EQ(labels(choose_ticks({-0.3, 0.3, false}, 7, 0.05)),
            (L{"-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"}));
  // The values are exact decimals: 0.3 is 3 / 10, not 3 * 0.1.
  for (const Tick& t : choose_ticks({-0.3, 0.3, false}, 7, 0.05))
    EXPECT_EQ(t.value, std::stod(t.label)) << t.label;
  // Ends whose three digits agree get more.
  EXPECT_EQ(labels(choose_ticks({1.0001, 1.0002, false}, 2, 0.1)), (L{"1.0001", "1.0002"}));
  const auto one = choose_ticks({5, 5, false}, 6, 0.1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].label, "5");
  EXPECT_EQ(one[0].position, 0.5);
}

TEST(Ticks, LogarithmicDecades) {
  using L = std::vector<std::string>;
  EXPECT_EQ(labels(choose_ticks({0.00186069024, 1.86069024, true}, 8, 0.05)),
            (L{"0.00186", "0.01", "0.1", "1", "1.86"}));
  // Too many decades for the room: every second, then every fifth.
  EXPECT_EQ(labels(choose_ticks({1e-10, 1e10, true}, 8, 0.02)),
            (L{"1e-10", "1e-5", "1", "1e5", "1e10"}));
  // Fewer than three powers of ten inside: 2 and 5 times them too.
  EXPECT_EQ(labels(choose_ticks({0.0139, 0.744, true}, 8, 0.074)),
            (L{"0.0139", "0.02", "0.05", "0.1", "0.2", "0.5", "0.744"}));
  // ... where they fit.
  EXPECT_EQ(labels(choose_ticks({0.0139, 0.744, true}, 4, 0.074)), (L{"0.0139", "0.1", "0.744"}));
  EXPECT_EQ(labels(choose_ticks({0.15, 3, true}, 8, 0.05)),
            (L{"0.15", "0.2", "0.5", "1", "2", "3"}));
  const Scale scale{0.00186069024, 1.86069024, true};
  for (const Tick& t : choose_ticks(scale, 8, 0.05))
    EXPECT_NEAR(t.position, scale.position(t.value), 1e-15);
}

}  // namespace
}  // namespace alta::image
