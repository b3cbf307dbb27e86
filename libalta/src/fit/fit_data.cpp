#include "alta/fit/fit_data.h"

#include <cmath>

#include "alta/error.h"
#include "alta/param/parametrization.h"

namespace alta::fit {

FitData FitData::from_samples(const stream::Header& header, const stream::SampleBlock& samples) {
  if (!param::is_directional(header.parametrization))
    throw DataError("the data's parametrization is UNKNOWN_INPUT: BRDF models need directions");
  FitData d;
  d.header = header;
  d.count = samples.size();
  d.channels = header.dim_out;
  d.directions.resize(d.count * param::kCartesianDim);
  param::to_cartesian(header.parametrization, samples.inputs().data(), d.count,
                      d.directions.data());
  d.values = samples.values();
  for (std::size_t i = 0; i < d.values.size(); ++i)
    if (!std::isfinite(d.values[i]))
      throw DataError("sample " + std::to_string(i / static_cast<std::size_t>(d.channels) + 1) +
                      " has a value that is not finite; clip or fix the data before fitting");
  return d;
}

}  // namespace alta::fit
