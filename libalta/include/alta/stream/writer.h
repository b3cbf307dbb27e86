// Writing an alta stream.
//
// A StreamWriter writes datasets to a file descriptor: begin() a dataset
// with its header, append() samples in any amounts (they are regrouped into
// chunks of kChunkSamples), finish() it to write its End frame. Datasets may
// follow one another; close() ends the stream with its Close frame, which
// says that the writer succeeded. The destructor neither finishes a dataset
// nor closes the stream: a tool that fails part way, even between
// datasets, leaves a stream without Close, which readers downstream report
// as truncated instead of taking it for complete.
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

  // Writes the Close frame: the stream is complete. Call it last, and only
  // on success; nothing may be written after it.
  void close();

  // Samples appended to the current (or last) dataset.
  std::uint64_t samples_written() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a Close frame counting the datasets and model frames written to fd
// since the stream's start (StreamWriter::close, and the model files of
// alta/model/model_file.h). Throws IoError when the write fails.
void write_close(int fd, std::uint64_t datasets, std::uint64_t models);

}  // namespace alta::stream
