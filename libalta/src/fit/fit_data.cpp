#include "alta/fit/fit_data.h"

#include <algorithm>
#include <cmath>

#include "alta/error.h"
#include "alta/param/parametrization.h"
#include "alta/stats/sample_measure.h"
#include "alta/stream/sample_check.h"
#include "alta/stream/sink.h"

namespace alta::fit {

void FitData::begin(const stream::Header& header) {
  if (!param::is_directional(header.parametrization))
    throw DataError(
        "the data's parametrization is UNKNOWN_INPUT: analytic models need "
        "directions; " +
        field("fitter") + " rational-ls fits any coordinates");
  header_ = header;
  samples_.reset(6, header.dim_out, keep_intervals_ == Intervals::kKeep && header.has_bounds());
  coordinates_.clear();
  measures_.clear();
}

void FitData::append(const stream::SampleView& v) {
  const std::size_t channels = static_cast<std::size_t>(v.dim_out);
  stream::check_samples(v, samples_.count(), "cannot fit the data", "the samples of a fit");
  if (has_intervals() && !v.has_bounds())
    throw DataError("a chunk's samples have no intervals though its dataset's header says so");
  if (find_measures_ == Measures::kFind)
    coordinates_.insert(coordinates_.end(), v.inputs.begin(), v.inputs.end());
  std::size_t done = 0;
  while (done < v.count) {
    const SampleBlocks::Slice to = samples_.extend(v.count - done);
    const std::size_t n = to.count;
    const double* y = v.values.data() + done * channels;
    param::to_cartesian(header_.parametrization, v.inputs.data() + done * v.dim_in, n, to.inputs);
    std::copy(y, y + n * channels, to.values);
    if (has_intervals()) {
      const double* lo = v.lower.data() + done * channels;
      const double* up = v.upper.data() + done * channels;
      std::copy(lo, lo + n * channels, to.lower);
      std::copy(up, up + n * channels, to.upper);
    }
    done += n;
  }
}

void FitData::finish() {
  if (find_measures_ == Measures::kSkip) return;
  auto found = stats::sample_measures(header_, coordinates_);
  std::vector<double>().swap(coordinates_);
  measure_rule_ = std::move(found.rule);
  double sum = 0;
  for (double m : found.measure) sum += m;
  if (found.measure.empty() || !(sum > 0) || !std::isfinite(sum)) {
    if (!found.measure.empty()) measure_rule_ = "the samples' cells have no measure";
    return;
  }
  const double scale = static_cast<double>(found.measure.size()) / sum;
  for (double& m : found.measure) m *= scale;
  measures_ = std::move(found.measure);
}

bool FitData::read(stream::StreamReader& reader) { return stream::copy_dataset(reader, *this); }

FitData FitData::from_samples(const stream::Header& header, const stream::SampleBlock& samples,
                              Measures measures, Intervals intervals) {
  FitData d(measures, intervals);
  stream::copy_dataset(header, samples, d);
  return d;
}

FitData FitData::subsample(std::size_t at_most) const {
  FitData d(find_measures_, keep_intervals_);
  d.header_ = header_;
  d.measure_rule_ = measure_rule_;
  const std::size_t n = count(),
                    stride =
                        at_most == 0 ? n : std::max<std::size_t>(1, (n + at_most - 1) / at_most);
  const std::size_t channels = static_cast<std::size_t>(header_.dim_out);
  d.samples_.reset(6, header_.dim_out, has_intervals());
  std::size_t s = 0;
  while (s < n) {
    const SampleBlocks::Slice to = d.samples_.extend((n - s + stride - 1) / stride);
    for (std::size_t k = 0; k < to.count; ++k, s += stride) {
      std::copy(direction(s), direction(s) + 6, to.inputs + 6 * k);
      std::copy(value(s), value(s) + channels, to.values + channels * k);
      if (has_intervals()) {
        std::copy(lower(s), lower(s) + channels, to.lower + channels * k);
        std::copy(upper(s), upper(s) + channels, to.upper + channels * k);
      }
      if (has_measures()) d.measures_.push_back(measures_[s]);
    }
  }
  return d;
}

}  // namespace alta::fit
