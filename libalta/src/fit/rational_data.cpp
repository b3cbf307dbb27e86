#include "alta/fit/rational_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "alta/error.h"
#include "alta/stream/reader.h"
#include "alta/stream/sink.h"

namespace alta::fit {
namespace {

std::string sample_name(std::size_t s) { return "sample " + std::to_string(s + 1); }

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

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
  std::size_t done = 0;
  while (done < v.count) {
    const std::size_t first = samples_.count();
    const SampleBlocks::Slice to = samples_.extend(v.count - done);
    const std::size_t n = to.count;
    const double* in = v.inputs.data() + done * din;
    const double* y = v.values.data() + done * dout;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < din; ++k) {
        const double x = in[i * din + k];
        if (!std::isfinite(x))
          throw DataError(sample_name(first + i) + " has coordinate " + std::to_string(k + 1) +
                          " = " + number(x) + ", which is not finite; clip or fix the data");
        input_min_[k] = std::min(input_min_[k], x);
        input_max_[k] = std::max(input_max_[k], x);
      }
      for (std::size_t c = 0; c < dout; ++c)
        if (!std::isfinite(y[i * dout + c]))
          throw DataError(sample_name(first + i) + " has value " + number(y[i * dout + c]) +
                          " in channel " + std::to_string(c + 1) +
                          ", which is not finite; clip or fix the data before fitting");
    }
    std::copy(in, in + n * din, to.inputs);
    std::copy(y, y + n * dout, to.values);
    if (has_intervals()) {
      const double* lo = v.lower.data() + done * dout;
      const double* up = v.upper.data() + done * dout;
      for (std::size_t i = 0; i < n * dout; ++i) {
        if (std::isfinite(lo[i]) && std::isfinite(up[i]) && lo[i] <= up[i]) continue;
        const std::string where =
            sample_name(first + i / dout) + ", channel " + std::to_string(i % dout + 1);
        if (!std::isfinite(lo[i]) || !std::isfinite(up[i]))
          throw DataError(where + " has an interval bound that is not finite [" + number(lo[i]) +
                          ", " + number(up[i]) + "]");
        throw DataError(where + " has a lower bound " + number(lo[i]) + " above its upper bound " +
                        number(up[i]) + "; swap or fix the bounds");
      }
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
                     " must be a finite number at least 0, not " + number(dt));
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
