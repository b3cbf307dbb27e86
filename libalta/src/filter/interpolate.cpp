#include "alta/filter/interpolate.h"

#include <algorithm>
#include <cmath>
#include <flann/flann.hpp>
#include <limits>

#include "alta/error.h"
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

void InterpolationOptions::validate() const {
  if (neighbours < 1 || neighbours > 1024)
    throw UsageError("the number of neighbours must be 1 to 1024, not " +
                     std::to_string(neighbours) + " (" + field("neighbours") + ")");
  if (!(power >= 0) || !std::isfinite(power) || power > 64)
    throw UsageError("the inverse distance power must be 0 to 64 (" + field("power") + ")");
  if (distance_parametrization && !param::is_directional(*distance_parametrization))
    throw UsageError("distances are measured in a directional parametrization (" +
                     field("distance_parametrization") + ")");
}

namespace {

using param::Parametrization;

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
  m.values = source.values();
  m.lo.assign(static_cast<std::size_t>(m.dim), std::numeric_limits<double>::infinity());
  m.hi.assign(static_cast<std::size_t>(m.dim), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < source.size(); ++i)
    for (int c = 0; c < m.dim; ++c) {
      const double x = m.points[i * static_cast<std::size_t>(m.dim) + static_cast<std::size_t>(c)];
      m.lo[static_cast<std::size_t>(c)] = std::min(m.lo[static_cast<std::size_t>(c)], x);
      m.hi[static_cast<std::size_t>(c)] = std::max(m.hi[static_cast<std::size_t>(c)], x);
    }
  // An exact tree (no randomised trees, no approximate search), so that
  // every run finds the same neighbours.
  flann::Matrix<double> data(m.points.data(), source.size(), static_cast<std::size_t>(m.dim));
  m.index =
      std::make_unique<flann::Index<flann::L2<double>>>(data, flann::KDTreeSingleIndexParams(12));
  m.index->buildIndex();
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
      const double slack = 1e-9 * std::max(m.hi[cc] - m.lo[cc], 1.0);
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
