#include "alta/fit/rational_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "alta/error.h"
#include "alta/stream/reader.h"
#include "alta/stream/sample_check.h"
#include "alta/stream/sink.h"
#include "util/text.h"

namespace alta::fit {

void RationalData::begin(const stream::Header& header) {
  if (header.dim_in < 1)
    throw DataError("the data has no input coordinate: a rational function needs at least one");
  if (header.dim_out < 1) throw DataError("the data has no value to fit");
  header_ = header;
  samples_.reset(header.dim_in, header.dim_out, header.has_bounds());
  input_min_.assign(static_cast<std::size_t>(header.dim_in),
                    std::numeric_limits<double>::infinity());
  input_max_.assign(input_min_.size(), -std::numeric_limits<double>::infinity());
}

void RationalData::append(const stream::SampleView& v) {
  if (v.dim_in != dim_in() || v.dim_out != channels() || v.has_bounds() != has_intervals())
    throw DataError("a chunk's dimensions disagree with its dataset's header");
  const std::size_t din = static_cast<std::size_t>(dim_in());
  const std::size_t dout = static_cast<std::size_t>(channels());
  stream::check_samples(v, samples_.count(), "cannot fit the data", "the samples of a fit");
  std::size_t done = 0;
  while (done < v.count) {
    const SampleBlocks::Slice to = samples_.extend(v.count - done);
    const std::size_t n = to.count;
    const double* in = v.inputs.data() + done * din;
    const double* y = v.values.data() + done * dout;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < din; ++k) {
        input_min_[k] = std::min(input_min_[k], in[i * din + k]);
        input_max_[k] = std::max(input_max_[k], in[i * din + k]);
      }
    std::copy(in, in + n * din, to.inputs);
    std::copy(y, y + n * dout, to.values);
    if (has_intervals()) {
      const double* lo = v.lower.data() + done * dout;
      const double* up = v.upper.data() + done * dout;
      std::copy(lo, lo + n * dout, to.lower);
      std::copy(up, up + n * dout, to.upper);
    }
    done += n;
  }
}

bool RationalData::read(stream::StreamReader& reader) {
  return stream::copy_dataset(reader, *this);
}

RationalData RationalData::from_samples(const stream::Header& header,
                                        const stream::SampleBlock& samples) {
  RationalData d;
  stream::copy_dataset(header, samples, d);
  return d;
}

void RationalData::make_intervals(double dt, IntervalWidth width) {
  if (!std::isfinite(dt) || dt < 0)
    throw UsageError(field(width == IntervalWidth::kAbsolute ? "dt" : "dt_relative") +
                     " must be a finite number at least 0, not " + util::shortest_number(dt));
  samples_.add_bounds();
  for (std::size_t b = 0; b < samples_.block_count(); ++b) {
    const stream::SampleView v = samples_.block(b);
    double* lower = samples_.lower_of_block(b);
    double* upper = samples_.upper_of_block(b);
    for (std::size_t i = 0; i < v.values.size(); ++i) {
      const double y = v.values[i];
      const double h = width == IntervalWidth::kAbsolute ? dt : dt * std::abs(y);
      lower[i] = y - h;
      upper[i] = y + h;
    }
  }
  header_.confidence = stream::Confidence::kSymmetric;
}

rational::RationalFunction function_for_data(const RationalData& data, rational::Basis basis,
                                             int numerator_terms, int denominator_terms) {
  if (data.count() == 0) throw DataError("the data holds no sample to fit");
  std::vector<double> min = data.input_min(), max = data.input_max();
  for (std::size_t k = 0; k < min.size(); ++k)
    if (!(min[k] < max[k])) {
      min[k] -= 0.5;
      max[k] += 0.5;
    }
  return rational::RationalFunction(basis, data.dim_in(), data.channels(), numerator_terms,
                                    denominator_terms, std::move(min), std::move(max));
}

}  // namespace alta::fit
