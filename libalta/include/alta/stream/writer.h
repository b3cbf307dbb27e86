// Writing an alta stream.
//
// A StreamWriter writes datasets to a file descriptor: begin() a dataset
// with its header, append() samples in any amounts (they are regrouped into
// chunks of kChunkSamples), finish() it to write its End frame. Datasets may
// follow one another. The destructor does not finish a dataset: a tool that
// fails part way leaves a stream without End, which readers downstream
// report as truncated instead of taking it for complete.
// Each frame goes to the descriptor as soon as it is complete: there is
// nothing to flush.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "alta/stream/header.h"
#include "alta/stream/samples.h"
#include "alta/stream/sink.h"

namespace alta::stream {

class StreamWriter : public SampleSink {
 public:
  // Writes to fd, which the writer does not close. Throws CannotCreateError
  // when fd is a terminal: binary data would only garble it.
  explicit StreamWriter(int fd);
  ~StreamWriter() override;
  StreamWriter(const StreamWriter&) = delete;
  StreamWriter& operator=(const StreamWriter&) = delete;

  // Starts a dataset. The header is validated; its sample_count, when set,
  // is checked against the samples appended when the dataset is finished.
  void begin(const Header& header) override;

  // Appends samples of the current dataset; their dimensions and bounds
  // must match its header.
  void append(const SampleView& samples) override;
  void append_sample(const double* in, const double* values, const double* lower = nullptr,
                     const double* upper = nullptr);

  // Writes the pending chunk and the End frame.
  void finish() override;

  // Samples appended to the current (or last) dataset.
  std::uint64_t samples_written() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace alta::stream
