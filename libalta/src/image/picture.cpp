#include "alta/image/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "alta/error.h"
#include "alta/image/font.h"
#include "alta/image/ticks.h"

namespace alta::image {
namespace {

constexpr double kDefaultDecades = 3;

// x in the shortest form that reads back the same, for messages.
std::string number(double x) {
  char buf[32];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

// The data's values: their least and largest, and their least positive.
struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double min_positive = std::numeric_limits<double>::infinity();
  std::size_t count = 0;
};

// Of every channel's values, or of a preview's luminances (log).
Extent extent(const ValueImage& image, bool luminances) {
  Extent e;
  const std::size_t step = luminances ? 3 : 1;
  for (std::size_t k = 0; k < image.values.size(); k += step) {
    const double* p = &image.values[k];
    const double v = luminances ? luminance(p[0], p[1], p[2]) : p[0];
    if (std::isnan(v)) continue;
    ++e.count;
    e.min = std::min(e.min, v);
    e.max = std::max(e.max, v);
    if (v > 0) e.min_positive = std::min(e.min_positive, v);
  }
  return e;
}

// The scale the options and the data make (picture.h says how).
Scale resolve_scale(const Extent& e, const PictureOptions& o) {
  Scale s;
  s.log = o.log;
  if (o.log) {
    if (o.max) {
      s.hi = *o.max;
    } else if (e.max > 0) {
      s.hi = e.max;
    } else {
      throw DataError("no value is positive (the largest is " + number(e.max) +
                      "), and a logarithmic scale (" + field("log") +
                      ") shows positive values: give its top with " + field("max"));
    }
    const double decades = o.decades.value_or(kDefaultDecades);
    s.lo = o.min ? *o.min : std::max(std::min(e.min_positive, s.hi), s.hi / std::pow(10, decades));
    if (!(s.lo > 0)) s.lo = std::numeric_limits<double>::min();  // decades beyond doubles
  } else if (o.mode == PictureMode::kPreview) {
    s.lo = o.min.value_or(0);
    s.hi = o.max.value_or(1);
  } else if (is_diverging(o.color_map)) {
    const double m = std::max(std::abs(e.min), std::abs(e.max));
    s.lo = o.min ? *o.min : o.max ? -*o.max : -m;
    s.hi = o.max ? *o.max : o.min ? -*o.min : m;
  } else {
    s.lo = o.min.value_or(e.min);
    s.hi = o.max.value_or(e.max);
  }
  if (!(s.lo <= s.hi)) {
    const bool lo_given = o.min.has_value(), hi_given = o.max.has_value();
    std::string why = lo_given && !hi_given ? "; the largest value is " + number(e.max)
                      : hi_given && !lo_given
                          ? "; the least value is " + number(o.log ? e.min_positive : e.min)
                          : "";
    throw DataError("the range of values to show is empty: from " + number(s.lo) + " (" +
                    field("min") + ") to " + number(s.hi) + " (" + field("max") + ")" + why);
  }
  return s;
}

// Black or white, whichever stands out more from the background (WCAG's
// contrast of relative luminances).
Rgba8 text_color(Rgba8 bg) {
  const double y =
      luminance(srgb_decode(bg.r / 255.0), srgb_decode(bg.g / 255.0), srgb_decode(bg.b / 255.0));
  return (y + 0.05) * (y + 0.05) > 0.05 * 1.05 ? Rgba8{0, 0, 0, 255} : Rgba8{255, 255, 255, 255};
}

}  // namespace

void PictureOptions::validate() const {
  const auto finite = [](std::optional<double> x, const char* name) {
    if (x && !std::isfinite(*x))
      throw UsageError(field(name) + " must be a finite number, not " + number(*x));
  };
  finite(min, "min");
  finite(max, "max");
  if (!std::isfinite(exposure))
    throw UsageError(field("exposure") + " must be a finite number, not " + number(exposure));
  if (min && max && !(*min < *max))
    throw UsageError(field("min") + " must be below " + field("max") + ": " + number(*min) +
                     " is not below " + number(*max));
  if (mode == PictureMode::kColorMap && exposure != 0)
    throw UsageError(
        field("exposure") + " applies to previews of RGB values, not to colour maps (" +
        field("color_map") + "), whose range " + field("min") + " and " + field("max") + " set");
  if (log && mode == PictureMode::kColorMap && is_diverging(color_map))
    throw UsageError("a logarithmic scale (" + field("log") +
                     ") shows positive values, and the diverging map is for values of either "
                     "sign");
  if (log) {
    if (min && !(*min > 0))
      throw UsageError("a logarithmic scale (" + field("log") + ") starts above 0, not at " +
                       number(*min) + " (" + field("min") + ")");
    if (max && !(*max > 0))
      throw UsageError("a logarithmic scale (" + field("log") + ") ends above 0, not at " +
                       number(*max) + " (" + field("max") + ")");
  }
  if (decades) {
    if (!log)
      throw UsageError(field("decades") + " sets the depth of a logarithmic scale: it needs " +
                       field("log"));
    if (min)
      throw UsageError(field("decades") + " and " + field("min") +
                       " both set the bottom of the scale: give one");
    if (!(*decades > 0 && *decades <= 600))
      throw UsageError(field("decades") + " must be above 0 and at most 600, not " +
                       number(*decades));
  }
  if (scale < 0 || scale > kMaxPictureSide)
    throw UsageError(field("scale") + " must be 1 to " + std::to_string(kMaxPictureSide) +
                     " (0 for automatic), not " + std::to_string(scale));
}

Picture render_picture(const ValueImage& image, const PictureOptions& o) {
  o.validate();
  const int W = image.width, H = image.height, C = image.channels;
  if (W <= 0 || H <= 0 || (C != 1 && C != 3) ||
      image.values.size() != static_cast<std::size_t>(W) * H * C)
    throw std::invalid_argument("render_picture: the values do not make a W x H x 1 or 3 image");
  if ((o.mode == PictureMode::kPreview) != (C == 3))
    throw std::invalid_argument("render_picture: a preview has 3 channels, a colour map 1");
  const Extent e = extent(image, o.mode == PictureMode::kPreview && o.log);
  if (e.count == 0) throw DataError("no pixel of the image has a sample");

  Picture pic;
  pic.scale = resolve_scale(e, o);
  pic.color_bar = o.wants_color_bar();
  const int K =
      o.scale ? o.scale : std::max(1, (kAutoScaleSide + std::max(W, H) - 1) / std::max(W, H));
  pic.scale_factor = K;
  const auto refuse_size = [&](std::uint64_t w, std::uint64_t h) {
    if (w > kMaxPictureSide || h > kMaxPictureSide || w * h > kMaxPicturePixels)
      throw DataError("the picture of " + std::to_string(W) + " x " + std::to_string(H) +
                      " pixels at " + std::to_string(K) + " x " + std::to_string(K) +
                      " picture pixels each (" + field("scale") + ") would be " +
                      std::to_string(w) + " x " + std::to_string(h) + ", more than " +
                      std::to_string(kMaxPictureSide) + " pixels a side or " +
                      std::to_string(kMaxPicturePixels) + " in all");
  };
  refuse_size(static_cast<std::uint64_t>(W) * K, static_cast<std::uint64_t>(H) * K);
  const int iw = W * K, ih = H * K;

  // The layout, in units u of the font's pixel: the data at the left, then
  // the bar in its frame, its ticks and their labels, margins all round.
  int cw = iw, ch = ih;
  int u = 1, margin = 0, area = 0, bar_x = 0, bar_w = 0, label_x = 0;
  std::vector<Tick> ticks;
  if (pic.color_bar) {
    u = std::clamp((ih + 50) / 150, 1, 4);  // 7-pixel digits up to 249 pixels, 14 up to 399
    margin = 6 * u;
    area = std::max(ih, 10 * kGlyphHeight * u);
    const int label_h = kGlyphHeight * u;
    const int max_ticks = std::clamp(area / (3 * label_h), 2, 8);
    ticks = choose_ticks(pic.scale, max_ticks, 1.8 * label_h / area);
    int label_w = 0;
    for (const Tick& t : ticks) label_w = std::max(label_w, text_width(t.label, u));
    bar_x = margin + iw + 6 * u;
    bar_w = 10 * u;
    label_x = bar_x + bar_w + u + 3 * u + 2 * u;
    refuse_size(static_cast<std::uint64_t>(label_x) + label_w + margin,
                static_cast<std::uint64_t>(area) + 2 * margin);
    cw = label_x + label_w + margin;
    ch = area + 2 * margin;
    pic.data_x = margin;
    pic.data_y = margin + (area - ih) / 2;
  }

  pic.raster = Raster(cw, ch, o.background);
  const Rgba8 empty =
      o.transparent ? Rgba8{o.background.r, o.background.g, o.background.b, 0} : o.background;
  const double gain = std::exp2(o.exposure);
  const Scale& s = pic.scale;
  const auto count = [&](double v) {
    if (v < s.lo) {
      ++pic.below;
      if (s.log && !(v > 0)) ++pic.not_positive;
    } else if (v > s.hi) {
      ++pic.above;
    }
  };
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double* v = &image.values[(static_cast<std::size_t>(j) * W + i) * C];
      Rgba8 c = empty;
      if (std::isnan(v[0])) {
        ++pic.empty;
      } else if (C == 3 && s.log) {
        // The luminance on the scale, the colour kept: each channel times
        // t / Y, so that the pixel's luminance becomes t.
        const double y = luminance(v[0], v[1], v[2]) * gain;
        count(y);
        const double f = y > 0 ? s.position(y) / y : 0;
        std::uint8_t code[3];
        for (int k = 0; k < 3; ++k) code[k] = to_8bit(srgb_encode(v[k] * gain * f));
        c = {code[0], code[1], code[2], 255};
      } else if (C == 3) {
        std::uint8_t code[3];
        for (int k = 0; k < 3; ++k) {
          count(v[k] * gain);
          code[k] = to_8bit(srgb_encode(s.position(v[k] * gain)));
        }
        c = {code[0], code[1], code[2], 255};
      } else {
        count(v[0]);
        c = map_color(o.color_map, s.position(v[0]));
      }
      // Row 0 of the data is the picture's bottom row.
      pic.raster.fill_rect(pic.data_x + i * K, pic.data_y + (H - 1 - j) * K, K, K, c);
    }

  if (pic.color_bar) {
    const Rgba8 ink = text_color(o.background);
    const int top = margin;
    for (int r = 0; r < area; ++r) {
      // The top row is the scale's top and the bottom row its bottom, so
      // that the bar's ends are the colours of the range's ends.
      const double t = 1 - static_cast<double>(r) / (area - 1);
      Rgba8 c;
      if (o.mode == PictureMode::kPreview) {
        const std::uint8_t g = to_8bit(srgb_encode(t));
        c = {g, g, g, 255};
      } else {
        c = map_color(o.color_map, t);
      }
      pic.raster.fill_rect(bar_x, top + r, bar_w, 1, c);
    }
    // A frame one unit outside the bar, and a tick and label per number.
    pic.raster.fill_rect(bar_x - u, top - u, bar_w + 2 * u, u, ink);
    pic.raster.fill_rect(bar_x - u, top + area, bar_w + 2 * u, u, ink);
    pic.raster.fill_rect(bar_x - u, top, u, area, ink);
    pic.raster.fill_rect(bar_x + bar_w, top, u, area, ink);
    const int label_h = kGlyphHeight * u;
    for (const Tick& t : ticks) {
      // The row holding the tick's value, and a line u high centred on it.
      const int y = top + static_cast<int>(std::lround((1 - t.position) * (area - 1)));
      const int line = std::clamp(y - (u - 1) / 2, top - u, top + area);
      pic.raster.fill_rect(bar_x + bar_w + u, line, 3 * u, u, ink);
      const int label_y =
          std::clamp(line - 3 * u, u, ch - label_h - u);  // its middle row on the line
      draw_text(pic.raster, label_x, label_y, t.label, ink, u);
    }
  }
  return pic;
}

}  // namespace alta::image
