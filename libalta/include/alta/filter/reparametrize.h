// Converting a dataset's input coordinates to another parametrization.
//
// A Reparametrizer is a filter: a SampleSink that converts every sample it
// receives (through direction pairs, a chunk at a time, with no allocation
// per sample) and passes it on. Values and bounds are unchanged: a BRDF's
// value does not depend on the coordinates used to name its directions.
#pragma once

#include <vector>

#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::filter {

class Reparametrizer : public stream::SampleSink {
 public:
  Reparametrizer(param::Parametrization to, stream::SampleSink& next) : to_(to), next_(next) {}

  // Throws DataError when the data's parametrization is not directional.
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

 private:
  param::Parametrization to_;
  param::Parametrization from_ = param::Parametrization::kUnknownInput;
  stream::SampleSink& next_;
  std::vector<double> directions_, coords_;
};

}  // namespace alta::filter
