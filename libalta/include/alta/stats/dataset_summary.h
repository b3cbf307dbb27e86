// What alta-info prints: a dataset's header, its sample count, and the
// range of every input coordinate and value channel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alta/stream/sink.h"

namespace alta::stats {

struct DatasetSummary {
  stream::Header header;
  std::uint64_t count = 0;
  std::vector<double> input_min, input_max;
  std::vector<double> value_min, value_max, value_sum;
  std::uint64_t negative_values = 0;  // samples with a channel below zero
};

// Summarizes every dataset it receives.
class Summarizer : public stream::SampleSink {
 public:
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override {}
  const std::vector<DatasetSummary>& summaries() const { return summaries_; }

 private:
  std::vector<DatasetSummary> summaries_;
};

// The summary as aligned, human-readable text.
std::string format_summary(const DatasetSummary& summary);

}  // namespace alta::stats
