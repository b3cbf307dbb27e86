// Samples prepared for fitting: converted once to directions, so that a
// model is evaluated without any parametrization conversion in the loop.
#pragma once

#include <cstddef>
#include <vector>

#include "alta/stream/header.h"
#include "alta/stream/samples.h"

namespace alta::fit {

struct FitData {
  std::size_t count = 0;
  int channels = 0;
  std::vector<double> directions;  // count * 6, CARTESIAN (V then L)
  std::vector<double> values;      // count * channels
  stream::Header header;           // of the dataset the samples came from

  // Converts a dataset's samples. Throws DataError when its
  // parametrization is not directional, or a value is not finite.
  static FitData from_samples(const stream::Header& header, const stream::SampleBlock& samples);
};

}  // namespace alta::fit
