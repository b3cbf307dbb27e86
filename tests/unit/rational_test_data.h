// Data for the rational fitters' tests: a file of tests/data as
// RationalData, and headers of UNKNOWN_INPUT data.
#pragma once

#include <string>

#include "alta/fit/rational_data.h"
#include "alta/io/alta_data_reader.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::test {

// The first dataset of tests/data/NAME (ALTA text).
inline fit::RationalData rational_data(const std::string& name) {
  stream::SampleCollector collector;
  io::read_alta_data(test_data(name), collector);
  auto& d = collector.datasets().at(0);
  return fit::RationalData::from_samples(d.header, d.samples);
}

inline stream::Header unknown_input(int dim_in, int dim_out) {
  stream::Header h;
  h.parametrization = param::Parametrization::kUnknownInput;
  h.dim_in = dim_in;
  h.dim_out = dim_out;
  return h;
}

}  // namespace alta::test
