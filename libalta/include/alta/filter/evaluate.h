// Evaluating a model at a dataset's positions (ALTA's brdf2data).
//
// A ModelEvaluator is a filter: every dataset it receives leaves with the
// same positions and the model's values there, one per model channel, in
// the model's output kind and units (and, for a spectral model, the
// wavelengths of the data it was fitted to). Confidence intervals are
// dropped: they belonged to the measured values, not to the model's.
#pragma once

#include <vector>

#include "alta/model/model.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::filter {

class ModelEvaluator : public stream::SampleSink {
 public:
  // model must outlive the filter.
  ModelEvaluator(const model::Model& model, stream::SampleSink& next)
      : model_(model), next_(next) {}

  // Throws DataError when the model cannot be evaluated in the data's
  // parametrization; append() when its value somewhere is not finite,
  // naming the first such sample.
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override { next_.finish(); }

 private:
  const model::Model& model_;
  stream::SampleSink& next_;
  param::Parametrization param_{};
  std::vector<double> values_;
  std::size_t evaluated_ = 0;  // samples of the current dataset
};

}  // namespace alta::filter
