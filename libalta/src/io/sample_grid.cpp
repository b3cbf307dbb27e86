// place_on_grid: the image grid of a 2-D dataset (alta/io/sample_grid.h).
#include "alta/io/sample_grid.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "alta/error.h"
#include "alta/io/number_format.h"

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

// The distinct values of one coordinate, increasing, values closer than a
// rounding error (1e-12 of the largest magnitude) taken as one: the first
// of them stands for all.
std::vector<double> distinct_values(const std::vector<double>& coords, int axis) {
  const std::size_t n = coords.size() / 2;
  // A grid repeats each value many times: a small table of the values last
  // seen, by hash, leaves about one copy of each to sort.
  constexpr int kBits = 12;
  std::array<std::uint64_t, std::size_t{1} << kBits> seen;
  seen.fill(0x7ff8dead0000beefu);  // a NaN: never a coordinate's bits
  std::vector<double> v;
  for (std::size_t s = 0; s < n; ++s) {
    const double x = coords[2 * s + axis];
    const auto bits = std::bit_cast<std::uint64_t>(x);
    auto& slot = seen[(bits * 0x9e3779b97f4a7c15u) >> (64 - kBits)];
    if (slot == bits) continue;
    slot = bits;
    v.push_back(x);
  }
  std::sort(v.begin(), v.end());
  const double same = 1e-12 * std::max({1.0, std::abs(v.front()), std::abs(v.back())});
  std::vector<double> out{v.front()};
  for (double x : v)
    if (x - out.back() > same) out.push_back(x);
  return out;
}

// The step of a regular lattice through the distinct values: the most
// common gap (the median: columns missing here and there, or a sample off
// the grid, do not move it), adjusted to span first to last in whole
// steps. 0 for one distinct value.
double lattice_step(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  std::vector<double> gaps;
  for (std::size_t k = 1; k < v.size(); ++k) gaps.push_back(v[k] - v[k - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  double step = gaps[gaps.size() / 2];
  const double steps = std::nearbyint((v.back() - v.front()) / step);
  if (steps >= 1 && steps < kMaxGridSide) step = (v.back() - v.front()) / steps;
  return step;
}

// One axis of a layout: the lattice's own cells, or ALTA's.
struct Axis {
  int cells = 0;
  double min = 0, max = 0;
};

std::optional<Axis> own_axis(const std::vector<double>& v, double step) {
  if (step == 0) return Axis{1, v.front(), v.front()};
  const double steps = std::nearbyint((v.back() - v.front()) / step);
  if (!(steps + 1 <= kMaxGridSide)) return std::nullopt;
  return Axis{static_cast<int>(steps) + 1, v.front() - step / 2, v.back() + step / 2};
}

std::optional<Axis> alta_axis(double step, double lo, double hi) {
  if (step == 0) return Axis{1, lo, hi};
  const double cells = std::nearbyint((hi - lo) / step);
  if (!(cells >= 1 && cells <= kMaxGridSide)) return std::nullopt;
  return Axis{static_cast<int>(cells), lo, hi};
}

// Where a sample lies between the centres of an axis, for a message.
std::string offset_text(double x, double lo, double hi, int cells, const char* what) {
  if (hi == lo) return std::string(what) + " is not " + format_double(lo) + " like the others'";
  const double f = (x - lo) * cells / (hi - lo) - 0.5;
  const double frac = std::abs(f - std::nearbyint(f));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", frac);
  return std::string(what) + " lies " + buf + " of a pixel from the nearest centre";
}

// The index of x among the distinct values v, which hold it within their
// rounding tolerance.
int index_of(const std::vector<double>& v, double x) {
  const auto it = std::upper_bound(v.begin(), v.end(), x);
  return static_cast<int>(it - v.begin()) - 1;  // x >= v[0]: the first stands for all
}

// The rectangle of a rectilinear axis: half a gap beyond its ends.
Axis rectilinear_axis(const std::vector<double>& v) {
  if (v.size() == 1) return {1, v.front(), v.front()};
  return {static_cast<int>(v.size()), v.front() - (v[1] - v[0]) / 2,
          v.back() + (v.back() - v[v.size() - 2]) / 2};
}

// Whether every column and every row of the rectilinear grid of v0 x v1
// holds two samples or more (or as many as there are rows, or columns).
bool well_filled(const std::vector<double>& coords, const std::vector<double>& v0,
                 const std::vector<double>& v1) {
  std::vector<std::uint32_t> per_column(v0.size()), per_row(v1.size());
  for (std::size_t s = 0; s < coords.size() / 2; ++s) {
    ++per_column[index_of(v0, coords[2 * s])];
    ++per_row[index_of(v1, coords[2 * s + 1])];
  }
  const auto least = [](const std::vector<std::uint32_t>& c, std::size_t others) {
    return *std::min_element(c.begin(), c.end()) >= std::min<std::size_t>(2, others);
  };
  return least(per_column, v1.size()) && least(per_row, v0.size());
}

}  // namespace

param::Parametrization image_parametrization(const stream::Header& h,
                                             std::optional<param::Parametrization> given,
                                             const std::string& holds) {
  param::Parametrization p = h.parametrization;
  if (p == param::Parametrization::kUnknownInput) {
    if (!given)
      throw DataError(
          "the data's parametrization is UNKNOWN_INPUT, and an image's pixels need "
          "to know what their two coordinates are: say it with " +
          field("parametrization"));
    if (h.dim_in != 2)
      throw DataError(holds + " a dataset of 2 coordinates, and this one has " +
                      std::to_string(h.dim_in));
    p = *given;
  } else if (given && *given != p) {
    throw DataError("the data is in " + std::string(param::name(p)) + ", not " +
                    std::string(param::name(*given)) + " (" + field("parametrization") +
                    "), which names what UNKNOWN_INPUT data is");
  }
  if (!has_image_layout(p))
    throw DataError(holds + " a dataset of 2 coordinates, and this one has " +
                    std::to_string(h.dim_in) + " (" + std::string(param::name(p)) + ")");
  return p;
}

std::string describe_grid(const SampleGrid& g) {
  switch (g.kind) {
    case GridKind::kAltaLayout:
      return "ALTA's layout of " + std::string(param::name(g.layout.parametrization));
    case GridKind::kRegular:
      return "the samples' own grid";
    case GridKind::kRectilinear:
      return "the samples' rectilinear grid";
  }
  return "";
}

SampleGrid place_on_grid(param::Parametrization p, const std::vector<double>& coords,
                         const std::string& what) {
  const std::size_t n = coords.size() / 2;
  if (n == 0) throw DataError(what + ": the dataset holds no sample, and an image needs one");
  SampleGrid g;
  const std::vector<double> v0 = distinct_values(coords, 0), v1 = distinct_values(coords, 1);
  const double step0 = lattice_step(v0), step1 = lattice_step(v1);

  // ALTA's layout when the samples' lattice is the whole of it, the
  // lattice's own otherwise, a rectilinear grid when there is no lattice.
  const ImageLayout alta = default_image_layout(p, 1, 1);
  const auto own0 = own_axis(v0, step0), own1 = own_axis(v1, step1);
  const auto alta0 = alta_axis(step0, alta.min[0], alta.max[0]);
  const auto alta1 = alta_axis(step1, alta.min[1], alta.max[1]);
  const auto fits = [&](const ImageLayout& l) {
    for (std::size_t s = 0; s < n; ++s)
      if (!pixel_of(l, {coords[2 * s], coords[2 * s + 1]})) return false;
    return true;
  };
  bool placed = false;
  if (own0 && own1 && alta0 && alta1 && alta0->cells == own0->cells &&
      alta1->cells == own1->cells) {
    g.layout = default_image_layout(p, alta0->cells, alta1->cells);
    placed = fits(g.layout);
    g.kind = GridKind::kAltaLayout;
  }
  const bool regular =
      own0 && own1 && static_cast<std::uint64_t>(own0->cells) * own1->cells <= kMaxGridPixels;
  if (!placed && regular) {
    g.layout = {p, own0->cells, own1->cells, {own0->min, own1->min}, {own0->max, own1->max}};
    placed = fits(g.layout);
    g.kind = GridKind::kRegular;
  }
  const bool rectilinear = !placed && v0.size() <= kMaxGridSide && v1.size() <= kMaxGridSide &&
                           static_cast<std::uint64_t>(v0.size()) * v1.size() <= kMaxGridPixels &&
                           well_filled(coords, v0, v1);
  if (!placed && !rectilinear && !regular)
    throw DataError(what + ": the samples are on no grid of at most " +
                    std::to_string(kMaxGridSide) + " x " + std::to_string(kMaxGridSide) +
                    " pixels: their distinct x0 run from " + format_double(v0.front()) + " to " +
                    format_double(v0.back()) + " and x1 from " + format_double(v1.front()) +
                    " to " + format_double(v1.back()) + " with no common step");
  // Not placed and not rectilinear: the regular lattice, to say which sample is off it.
  const int W = rectilinear ? static_cast<int>(v0.size()) : g.layout.width;
  const int H = rectilinear ? static_cast<int>(v1.size()) : g.layout.height;
  if (rectilinear) {
    const Axis a0 = rectilinear_axis(v0), a1 = rectilinear_axis(v1);
    g.kind = GridKind::kRectilinear;
    g.layout = {p, W, H, {a0.min, a1.min}, {a0.max, a1.max}};
  }
  const ImageLayout& l = g.layout;

  // Every sample on a pixel of its own, and one position per column and row.
  std::vector<double> column_formula(W), row_formula(H);
  for (int i = 0; i < W; ++i) column_formula[i] = rectilinear ? v0[i] : pixel_position(l, i, 0)[0];
  for (int j = 0; j < H; ++j) row_formula[j] = rectilinear ? v1[j] : pixel_position(l, 0, j)[1];
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  g.columns.assign(W, kNaN);
  g.rows.assign(H, kNaN);
  g.owner.assign(static_cast<std::size_t>(W) * H, 0);
  for (std::size_t s = 0; s < n; ++s) {
    const double* x = &coords[2 * s];
    Pixel px;
    if (rectilinear) {
      px = {index_of(v0, x[0]), index_of(v1, x[1])};
    } else if (const auto found = pixel_of(l, {x[0], x[1]})) {
      px = *found;
    } else {
      const bool column_off = !pixel_of({p, W, 1, {l.min[0], 0}, {l.max[0], 1}}, {x[0], 0.5});
      throw DataError(what + ": " + sample_name(s, x) + " is not on the grid of the others (" +
                      size_name(l) + " pixels from " + format_double(column_formula[0]) + ", " +
                      format_double(row_formula[0]) + " to " +
                      format_double(column_formula[W - 1]) + ", " +
                      format_double(row_formula[H - 1]) + "): its " +
                      (column_off ? offset_text(x[0], l.min[0], l.max[0], W, "x0")
                                  : offset_text(x[1], l.min[1], l.max[1], H, "x1")));
    }
    auto& owner = g.owner[static_cast<std::size_t>(px.j) * W + px.i];
    if (owner)
      throw DataError(what + ": " + sample_name(owner - 1, &coords[2 * (owner - 1)]) + " and " +
                      sample_name(s, x) + " are on the same pixel (" + std::to_string(px.i) + ", " +
                      std::to_string(px.j) + ") of the " + size_name(l) + " image");
    owner = static_cast<std::uint32_t>(s + 1);
    bool moved = false;
    for (auto [axis, k] : {std::pair{&g.columns, px.i}, std::pair{&g.rows, px.j}}) {
      double& position = (*axis)[k];
      const double given = x[axis == &g.columns ? 0 : 1];
      if (std::isnan(position))
        position = given;
      else
        moved |= position != given;
    }
    g.moved += moved;
  }
  bool exact = !rectilinear;
  for (int i = 0; i < W; ++i) {
    if (std::isnan(g.columns[i])) g.columns[i] = column_formula[i];
    exact &= g.columns[i] == column_formula[i];
  }
  for (int j = 0; j < H; ++j) {
    if (std::isnan(g.rows[j])) g.rows[j] = row_formula[j];
    exact &= g.rows[j] == row_formula[j];
  }
  g.axes_recorded = !exact;
  g.empty = static_cast<std::size_t>(std::count(g.owner.begin(), g.owner.end(), 0u));
  return g;
}

}  // namespace alta::io
