#include "alta/filter/color.h"

#include <string>

#include "alta/color/srgb.h"
#include "alta/error.h"

namespace alta::filter {

using param::OutputKind;

namespace {

bool is_target(OutputKind k) {
  return k == OutputKind::kXyz || k == OutputKind::kRgb || k == OutputKind::kLuminance;
}

std::vector<double> flat(const color::Matrix3& m) {
  std::vector<double> out;
  for (const auto& row : m) out.insert(out.end(), row.begin(), row.end());
  return out;
}

// a (r x n) times b (n x c).
std::vector<double> product(const std::vector<double>& a, const std::vector<double>& b, int r,
                            int n, int c) {
  std::vector<double> out(static_cast<std::size_t>(r) * c, 0.0);
  for (int i = 0; i < r; ++i)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < c; ++j) out[i * c + j] += a[i * n + k] * b[k * c + j];
  return out;
}

}  // namespace

void ColorOptions::validate() const {
  if (!is_target(to))
    throw UsageError(field("to") + " is " + std::string(param::name(to)) +
                     "; colour conversion gives xyz, rgb or luminance");
}

ColorConverter::ColorConverter(ColorOptions options, stream::SampleSink& next)
    : options_(options), next_(next) {
  options_.validate();
}

void ColorConverter::begin(const stream::Header& header) {
  const OutputKind from = header.output_kind, to = options_.to;
  ColorConversion c;
  c.from = from;
  c.to = to;
  std::vector<double> xyz;  // 3 x columns: the input's XYZ
  switch (from) {
    case OutputKind::kSpectral: {
      const auto w = color::spectral_weights(header.wavelengths, options_.illuminant);
      xyz = w.weights;
      c.wavelengths = static_cast<int>(header.wavelengths.size());
      c.first = header.wavelengths.front();
      c.last = header.wavelengths.back();
      c.widest_step = w.widest_step;
      c.missing = w.missing;
      break;
    }
    case OutputKind::kRgb:
      xyz = flat(color::srgb_to_xyz());
      break;
    case OutputKind::kXyz:
      xyz = flat(color::Matrix3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
      break;
    case OutputKind::kLuminance:
      if (to == OutputKind::kLuminance) break;
      throw DataError("the values are luminance, one channel: they hold no colour to give as " +
                      std::string(param::name(to)));
    case OutputKind::kUnspecified:
      throw DataError("the values are of no stated kind (" + std::to_string(header.dim_out) +
                      (header.dim_out == 1 ? " channel" : " channels") +
                      "); colour conversion takes spectral, rgb or xyz values");
  }
  columns_ = header.dim_out;
  identity_ = from == to;
  c.unchanged = identity_;
  conversions_.push_back(c);
  stream::Header out = header;
  if (!identity_) {
    if (to == OutputKind::kXyz) {
      matrix_ = xyz;
      rows_ = 3;
    } else if (to == OutputKind::kRgb) {
      matrix_ = product(flat(color::xyz_to_srgb()), xyz, 3, 3, columns_);
      rows_ = 3;
    } else {
      matrix_.assign(xyz.begin() + columns_, xyz.begin() + 2 * columns_);  // Y
      rows_ = 1;
    }
    out.output_kind = to;
    out.dim_out = rows_;
    out.wavelengths.clear();
    if (from == OutputKind::kSpectral)
      out.set_metadata("ILLUMINANT", std::string(color::name(options_.illuminant)));
    block_.reset(header.dim_in, rows_, header.has_bounds());
    block_.reserve(stream::kChunkSamples);
  }
  next_.begin(out);
}

void ColorConverter::append(const stream::SampleView& v) {
  if (identity_) return next_.append(v);
  block_.clear();
  auto& inputs = block_.inputs();
  inputs.assign(v.inputs.begin(), v.inputs.end());
  const auto n = static_cast<std::size_t>(columns_), r = static_cast<std::size_t>(rows_);
  auto& values = block_.values();
  values.assign(v.count * r, 0.0);
  for (std::size_t i = 0; i < v.count; ++i)
    for (std::size_t k = 0; k < r; ++k) {
      double sum = 0;
      for (std::size_t j = 0; j < n; ++j) sum += matrix_[k * n + j] * v.values[i * n + j];
      values[i * r + k] = sum;
    }
  if (v.has_bounds()) {
    auto &lower = block_.lower(), &upper = block_.upper();
    lower.assign(v.count * r, 0.0);
    upper.assign(v.count * r, 0.0);
    for (std::size_t i = 0; i < v.count; ++i)
      for (std::size_t k = 0; k < r; ++k) {
        double lo = 0, hi = 0;
        for (std::size_t j = 0; j < n; ++j) {
          const double m = matrix_[k * n + j];
          const double a = m * v.lower[i * n + j], b = m * v.upper[i * n + j];
          lo += m >= 0 ? a : b;
          hi += m >= 0 ? b : a;
        }
        lower[i * r + k] = lo;
        upper[i * r + k] = hi;
      }
  }
  next_.append(block_.view());
}

}  // namespace alta::filter
