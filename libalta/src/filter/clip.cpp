#include "alta/filter/clip.h"

#include <string>

#include "alta/error.h"

namespace alta::filter {

using stream::Header;
using stream::kChunkSamples;
using stream::SampleView;

namespace {

// name: the ClipOptions field that holds bound.
void check_length(const std::vector<double>& bound, int dim, const char* name, const char* what) {
  if (!bound.empty() && bound.size() != static_cast<std::size_t>(dim))
    throw UsageError(field(name) + " has " + std::to_string(bound.size()) +
                     " values, but the data has " + std::to_string(dim) + " " + what);
}

bool inside(const double* x, std::size_t n, const std::vector<double>& lo,
            const std::vector<double>& hi) {
  for (std::size_t k = 0; k < n; ++k) {
    if (!lo.empty() && x[k] < lo[k]) return false;
    if (!hi.empty() && x[k] > hi[k]) return false;
  }
  return true;
}

}  // namespace

void ClipFilter::begin(const Header& header) {
  check_length(options_.min, header.dim_in, "min", "input dimensions");
  check_length(options_.max, header.dim_in, "max", "input dimensions");
  check_length(options_.ymin, header.dim_out, "ymin", "value channels");
  check_length(options_.ymax, header.dim_out, "ymax", "value channels");
  block_.reset(header.dim_in, header.dim_out, header.has_bounds());
  block_.reserve(kChunkSamples);
  Header out = header;
  out.sample_count.reset();  // unknown until every sample is tested
  next_.begin(out);
}

void ClipFilter::append(const SampleView& v) {
  block_.clear();
  const auto din = static_cast<std::size_t>(v.dim_in), dout = static_cast<std::size_t>(v.dim_out);
  for (std::size_t i = 0; i < v.count; ++i) {
    const double* x = v.input(i);
    const double* y = v.value(i);
    if (inside(x, din, options_.min, options_.max) &&
        inside(y, dout, options_.ymin, options_.ymax)) {
      block_.push_back(x, y, v.has_bounds() ? v.lower.data() + i * dout : nullptr,
                       v.has_bounds() ? v.upper.data() + i * dout : nullptr);
      ++kept_;
    } else {
      ++dropped_;
    }
  }
  if (block_.size()) next_.append(block_.view());
}

}  // namespace alta::filter
