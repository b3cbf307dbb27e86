#include "alta/fit/fit_data.h"

#include <cmath>

#include "alta/error.h"
#include "alta/param/parametrization.h"

namespace alta::fit {

void FitData::begin(const stream::Header& header) {
  if (!param::is_directional(header.parametrization))
    throw DataError("the data's parametrization is UNKNOWN_INPUT: analytic models need "
                    "directions; --fitter rational-ls fits any coordinates");
  header_ = header;
  count_ = 0;
  directions_.clear();
  values_.clear();
}

void FitData::append(const stream::SampleView& v) {
  const std::size_t channels = static_cast<std::size_t>(v.dim_out);
  std::size_t done = 0;
  while (done < v.count) {
    if (count_ % stream::kChunkSamples == 0) {
      directions_.emplace_back();
      directions_.back().reserve(6 * stream::kChunkSamples);
      values_.emplace_back();
      values_.back().reserve(channels * stream::kChunkSamples);
    }
    const std::size_t room = stream::kChunkSamples - count_ % stream::kChunkSamples;
    const std::size_t n = std::min(room, v.count - done);
    auto& dirs = directions_.back();
    const std::size_t at = dirs.size();
    dirs.resize(at + 6 * n);
    param::to_cartesian(header_.parametrization, v.inputs.data() + done * v.dim_in, n,
                        dirs.data() + at);
    auto& vals = values_.back();
    const double* y = v.values.data() + done * channels;
    for (std::size_t i = 0; i < n * channels; ++i)
      if (!std::isfinite(y[i]))
        throw DataError("sample " + std::to_string(count_ + i / channels + 1) +
                        " has a value that is not finite; clip or fix the data before fitting");
    vals.insert(vals.end(), y, y + n * channels);
    count_ += n;
    done += n;
  }
}

bool FitData::read(stream::StreamReader& reader) {
  stream::Header h;
  if (!reader.next_dataset(h)) return false;
  begin(h);
  stream::SampleView v;
  while (reader.next_chunk(v)) append(v);
  return true;
}

FitData FitData::from_samples(const stream::Header& header, const stream::SampleBlock& samples) {
  FitData d;
  d.begin(header);
  d.append(samples.view());
  return d;
}

}  // namespace alta::fit
