#include "alta/filter/interpolate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <flann/flann.hpp>
#include <limits>
#include <numbers>

#include "alta/error.h"
#include "alta/filter/rectilinear_grid.h"
#include "alta/stream/sample_check.h"

namespace alta::filter {

std::optional<Outside> parse_outside(std::string_view name) {
  if (name == "drop") return Outside::kDrop;
  if (name == "nearest") return Outside::kNearest;
  if (name == "zero") return Outside::kZero;
  return std::nullopt;
}

std::string_view name(Outside o) {
  switch (o) {
    case Outside::kDrop:
      return "drop";
    case Outside::kNearest:
      return "nearest";
    case Outside::kZero:
      return "zero";
  }
  return "drop";
}

std::optional<InterpolationMethod> parse_method(std::string_view name) {
  if (name == "idw") return InterpolationMethod::kInverseDistance;
  if (name == "linear") return InterpolationMethod::kMultilinear;
  if (name == "nearest") return InterpolationMethod::kNearestNode;
  return std::nullopt;
}

void InterpolationOptions::validate() const {
  if (neighbours < 1 || neighbours > 1024)
    throw UsageError("the number of neighbours must be 1 to 1024, not " +
                     std::to_string(neighbours) + " (" + field("neighbours") + ")");
  if (!(power >= 0) || !std::isfinite(power) || power > 64)
    throw UsageError("the inverse distance power must be 0 to 64 (" + field("power") + ")");
  if (distance_parametrization && method != InterpolationMethod::kInverseDistance)
    throw UsageError(
        "a grid interpolates in its own coordinates; distances are measured for "
        "inverse distance weighting only (" +
        field("distance_parametrization") + ")");
  if (distance_parametrization && !param::is_directional(*distance_parametrization))
    throw UsageError("distances are measured in a directional parametrization (" +
                     field("distance_parametrization") + ")");
}

namespace {

using param::Parametrization;

// The grid methods' coordinates at most (a cell has 2^d corners).
constexpr std::size_t kMaxGridDim = 8;

// Coordinates of n positions of p (dim each) in the distance
// parametrization q, into out; below[i] whether either direction of
// position i is under the horizon (false where p is not directional and
// the positions are taken as they are).
void to_distance_coordinates(Parametrization p, int dim, const double* in, std::size_t n,
                             Parametrization q, std::vector<double>& out,
                             std::vector<char>& below) {
  below.assign(n, 0);
  if (p == q && !param::is_directional(p)) {
    out.assign(in, in + n * static_cast<std::size_t>(dim));
    return;
  }
  if (!param::is_directional(p))
    throw DataError("positions in UNKNOWN_INPUT cannot be converted to " +
                    std::string(param::name(q)) + ", where distances are measured");
  std::vector<double> pairs(n * param::kCartesianDim);
  param::to_cartesian(p, in, n, pairs.data());
  for (std::size_t i = 0; i < n; ++i) {
    const double* d = pairs.data() + i * param::kCartesianDim;
    below[i] = d[2] < 0 || d[5] < 0;
  }
  if (q == p) {
    out.assign(in, in + n * static_cast<std::size_t>(dim));
    return;
  }
  out.resize(n * static_cast<std::size_t>(param::dimension(q)));
  param::from_cartesian(q, pairs.data(), n, out.data());
}

}  // namespace

struct Interpolant::Impl {
  stream::Header header;
  Parametrization distance{};
  int dim = 0;       // of the distance coordinates
  int channels = 0;  // values per sample
  std::vector<double> points, values;
  std::vector<double> lo, hi;  // the box the points span
  bool holds_below = false;    // samples below the horizon: positions there are data too
  std::unique_ptr<flann::Index<flann::L2<double>>> index;
  // The grid methods: per coordinate its nodes, ascending, and its period
  // (0: none); per node the sample there, or -1.
  InterpolationMethod method = InterpolationMethod::kInverseDistance;
  std::vector<std::vector<double>> axes;
  std::vector<double> periods;
  std::vector<std::int64_t> node_sample;

  void build_grid(std::size_t n);
  // One position's values (true) or none: outside the grid (false).
  bool grid_value(double* x, double* out) const;
  int k = 1;
  double power = 2;
  Outside outside = Outside::kDrop;
};

Interpolant::Interpolant(const stream::Header& h, const stream::SampleBlock& source,
                         const InterpolationOptions& o)
    : impl_(std::make_unique<Impl>()) {
  o.validate();
  if (source.size() == 0) throw DataError("the source dataset holds no samples to interpolate");
  Impl& m = *impl_;
  m.header = h;
  m.distance = o.distance_parametrization.value_or(h.parametrization);
  m.channels = h.dim_out;
  m.k = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(o.neighbours), source.size()));
  m.power = o.power;
  m.outside = o.outside;
  std::vector<char> below;
  to_distance_coordinates(h.parametrization, h.dim_in, source.inputs().data(), source.size(),
                          m.distance, m.points, below);
  m.holds_below = std::find(below.begin(), below.end(), 1) != below.end();
  m.dim = m.distance == h.parametrization && !param::is_directional(m.distance)
              ? h.dim_in
              : param::dimension(m.distance);
  m.values.assign(source.values().begin(), source.values().end());
  m.lo.assign(static_cast<std::size_t>(m.dim), std::numeric_limits<double>::infinity());
  m.hi.assign(static_cast<std::size_t>(m.dim), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < source.size(); ++i)
    for (int c = 0; c < m.dim; ++c) {
      const double x = m.points[i * static_cast<std::size_t>(m.dim) + static_cast<std::size_t>(c)];
      m.lo[static_cast<std::size_t>(c)] = std::min(m.lo[static_cast<std::size_t>(c)], x);
      m.hi[static_cast<std::size_t>(c)] = std::max(m.hi[static_cast<std::size_t>(c)], x);
    }
  m.method = o.method;
  if (m.method != InterpolationMethod::kInverseDistance) {
    m.build_grid(source.size());
    return;
  }
  // An exact tree (no randomised trees, no approximate search), so that
  // every run finds the same neighbours.
  flann::Matrix<double> data(m.points.data(), source.size(), static_cast<std::size_t>(m.dim));
  m.index =
      std::make_unique<flann::Index<flann::L2<double>>>(data, flann::KDTreeSingleIndexParams(12));
  m.index->buildIndex();
}

void Interpolant::Impl::build_grid(std::size_t n) {
  const auto d = static_cast<std::size_t>(dim);
  if (d > kMaxGridDim)
    throw DataError("a grid of " + std::to_string(d) + " coordinates; the grid methods take " +
                    std::to_string(kMaxGridDim) + " at most");
  std::string why;
  auto grid = find_rectilinear_grid(points.data(), n, dim, 8, &why);
  if (!grid)
    throw DataError("the source's samples are not on a grid: " + why +
                    "; use inverse distance weighting");
  axes = std::move(grid->axes);
  node_sample = std::move(grid->node_sample);
  const auto coords = param::coordinates(header.parametrization);
  periods.assign(d, 0);
  for (std::size_t c = 0; c < d && c < coords.size(); ++c) {
    if (coords[c].kind != param::CoordinateKind::kAzimuth) continue;
    // phi_d and phi_d + pi are one configuration, light and view exchanged:
    // a grid of half a turn (MERL's) stands for both.
    const double span = axes[c].back() - axes[c].front();
    periods[c] = coords[c].name == "phi_d" && span < std::numbers::pi ? std::numbers::pi
                                                                      : 2 * std::numbers::pi;
  }
}

bool Interpolant::Impl::grid_value(double* x, double* out) const {
  const auto d = static_cast<std::size_t>(dim);
  const auto channels_n = static_cast<std::size_t>(channels);
  // Per coordinate: the cell's two nodes and the weight of the second.
  std::size_t lower[kMaxGridDim], upper[kMaxGridDim];
  double t[kMaxGridDim];
  for (std::size_t c = 0; c < d; ++c) {
    const auto& a = axes[c];
    double v = x[c];
    const double slack = 1e-12 * std::max(a.back() - a.front(), 1.0);
    if (periods[c] > 0) {
      v = a.front() + std::fmod(std::fmod(v - a.front(), periods[c]) + periods[c], periods[c]);
      const double wrap = a.front() + periods[c];  // the first node, a period on
      if (v > a.back() + slack && a.size() > 1) {
        // Past the last node: the cell from it to the first node a period
        // on, when the grid spans the whole period (its nodes no farther
        // apart there than elsewhere).
        double widest = 0;
        for (std::size_t k = 1; k < a.size(); ++k) widest = std::max(widest, a[k] - a[k - 1]);
        if (wrap - a.back() > widest * (1 + 1e-9)) return false;
        lower[c] = a.size() - 1;
        upper[c] = 0;
        t[c] = (v - a.back()) / (wrap - a.back());
        continue;
      }
    }
    if (v < a.front() - slack || v > a.back() + slack) return false;
    v = std::clamp(v, a.front(), a.back());
    if (a.size() == 1) {
      lower[c] = upper[c] = 0;
      t[c] = 0;
      continue;
    }
    auto k = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), v) - a.begin());
    k = std::clamp<std::size_t>(k, 1, a.size() - 1) - 1;
    lower[c] = k;
    upper[c] = k + 1;
    t[c] = (v - a[k]) / (a[k + 1] - a[k]);
  }
  std::fill(out, out + channels_n, 0.0);
  double total = 0, best = -1;
  std::int64_t nearest = -1;
  for (std::size_t corner = 0; corner < (std::size_t{1} << d); ++corner) {
    std::size_t node = 0;
    double w = 1;
    bool exists = true;
    for (std::size_t c = 0; c < d; ++c) {
      const bool up = (corner >> c) & 1;
      if (up && axes[c].size() == 1) {
        exists = false;
        break;
      }
      node = node * axes[c].size() + (up ? upper[c] : lower[c]);
      w *= up ? t[c] : 1 - t[c];
    }
    if (!exists) continue;
    const std::int64_t s = node_sample[node];
    if (s < 0 || w <= 0) continue;
    if (w > best) {
      best = w;
      nearest = s;
    }
    total += w;
    for (std::size_t c = 0; c < channels_n; ++c)
      out[c] += w * values[static_cast<std::size_t>(s) * channels_n + c];
  }
  if (nearest < 0) return false;  // every corner of the cell is missing
  if (method == InterpolationMethod::kNearestNode) {
    std::copy_n(values.data() + static_cast<std::size_t>(nearest) * channels_n, channels_n, out);
    return true;
  }
  for (std::size_t c = 0; c < channels_n; ++c) out[c] /= total;
  return true;
}

Interpolant::~Interpolant() = default;

const stream::Header& Interpolant::source_header() const { return impl_->header; }
int Interpolant::channels() const { return impl_->channels; }

void Interpolant::evaluate(Parametrization p, int dim, const double* positions, std::size_t n,
                           double* values, std::vector<char>& kept) const {
  const Impl& m = *impl_;
  if (!param::is_directional(p) && dim != m.dim)
    throw DataError("positions of " + std::to_string(dim) + " coordinates, but the source's have " +
                    std::to_string(m.dim));
  std::vector<double> q;
  std::vector<char> below;
  to_distance_coordinates(p, dim, positions, n, m.distance, q, below);
  kept.assign(n, 1);
  const auto channels = static_cast<std::size_t>(m.channels);
  std::fill(values, values + n * channels, 0.0);
  if (n == 0) return;
  if (m.method != InterpolationMethod::kInverseDistance) {
    for (std::size_t i = 0; i < n; ++i) {
      double* out = values + i * channels;
      if (!(below[i] && !m.holds_below) &&
          m.grid_value(q.data() + i * static_cast<std::size_t>(m.dim), out))
        continue;
      std::fill(out, out + channels, 0.0);
      if (m.outside == Outside::kDrop) kept[i] = 0;
      // Nearest: the node nearest within the grid's range, the position
      // brought there coordinate by coordinate.
      if (m.outside == Outside::kNearest) {
        std::vector<double> x(q.begin() + static_cast<std::ptrdiff_t>(i) * m.dim,
                              q.begin() + static_cast<std::ptrdiff_t>(i + 1) * m.dim);
        for (std::size_t c = 0; c < x.size(); ++c)
          x[c] = std::clamp(x[c], m.axes[c].front(), m.axes[c].back());
        if (!m.grid_value(x.data(), out)) std::fill(out, out + channels, 0.0);
      }
    }
    return;
  }
  const auto k = static_cast<std::size_t>(m.k);
  std::vector<std::size_t> indices(n * k);
  std::vector<double> distances(n * k);  // squared
  flann::Matrix<double> query(q.data(), n, static_cast<std::size_t>(m.dim));
  flann::Matrix<std::size_t> found(indices.data(), n, k);
  flann::Matrix<double> dist(distances.data(), n, k);
  flann::SearchParams search;
  search.checks = flann::FLANN_CHECKS_UNLIMITED;
  search.cores = 1;
  search.sorted = true;
  m.index->knnSearch(query, found, dist, k, search);
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = q.data() + i * static_cast<std::size_t>(m.dim);
    bool outside = below[i] && !m.holds_below;
    for (int c = 0; c < m.dim && !outside; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      const double slack = 1e-4 * std::max(m.hi[cc] - m.lo[cc], 1e-300);
      outside = x[c] < m.lo[cc] - slack || x[c] > m.hi[cc] + slack;
    }
    double* out = values + i * channels;
    const std::size_t* nb = indices.data() + i * k;
    const double* d2 = distances.data() + i * k;
    if (outside) {
      if (m.outside == Outside::kDrop) {
        kept[i] = 0;
      } else if (m.outside == Outside::kNearest) {
        std::copy_n(m.values.data() + nb[0] * channels, channels, out);
      }
      continue;
    }
    // Samples at the position itself: their mean, no weights to divide.
    constexpr double kSame = 1e-24;  // (1e-12)^2
    std::size_t same = 0;
    for (std::size_t j = 0; j < k && d2[j] <= kSame; ++j) {
      ++same;
      for (std::size_t c = 0; c < channels; ++c) out[c] += m.values[nb[j] * channels + c];
    }
    if (same) {
      for (std::size_t c = 0; c < channels; ++c) out[c] /= static_cast<double>(same);
      continue;
    }
    double total = 0;
    for (std::size_t j = 0; j < k; ++j) {
      const double w = std::pow(d2[j], -0.5 * m.power);
      total += w;
      for (std::size_t c = 0; c < channels; ++c) out[c] += w * m.values[nb[j] * channels + c];
    }
    for (std::size_t c = 0; c < channels; ++c) out[c] /= total;
  }
}

void InterpolatingFilter::begin(const stream::Header& h) {
  param_ = h.parametrization;
  const stream::Header& s = interpolant_.source_header();
  stream::Header out = h;
  out.dim_out = s.dim_out;
  out.output_kind = s.output_kind;
  out.units = s.units;
  out.wavelengths = s.wavelengths;
  out.confidence = stream::Confidence::kNone;
  out.sample_count.reset();
  next_.begin(out);
}

void InterpolatingFilter::append(const stream::SampleView& v) {
  const auto channels = static_cast<std::size_t>(interpolant_.channels());
  values_.resize(v.count * channels);
  interpolant_.evaluate(param_, v.dim_in, v.inputs.data(), v.count, values_.data(), kept_flags_);
  if (std::find(kept_flags_.begin(), kept_flags_.end(), 0) == kept_flags_.end()) {
    // Every position kept (the usual case): the block's own inputs go on.
    kept_ += v.count;
    if (v.count)
      next_.append({v.count, v.dim_in, static_cast<int>(channels), v.inputs, values_, {}, {}});
    return;
  }
  // Kept samples moved to the front, in order.
  inputs_.clear();
  std::size_t n = 0;
  const auto din = static_cast<std::size_t>(v.dim_in);
  for (std::size_t i = 0; i < v.count; ++i) {
    if (!kept_flags_[i]) continue;
    inputs_.insert(inputs_.end(), v.inputs.begin() + static_cast<std::ptrdiff_t>(i * din),
                   v.inputs.begin() + static_cast<std::ptrdiff_t>((i + 1) * din));
    std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(i * channels), channels,
                values_.begin() + static_cast<std::ptrdiff_t>(n * channels));
    ++n;
  }
  kept_ += n;
  dropped_ += v.count - n;
  if (n == 0) return;
  next_.append({n,
                v.dim_in,
                static_cast<int>(channels),
                inputs_,
                std::span<const double>(values_.data(), n * channels),
                {},
                {}});
}

}  // namespace alta::filter
