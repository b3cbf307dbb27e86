// ALTA's data files, text and binary.
//
// Text: '#KEY value' header lines (optionally between #ALTA_BEGIN_HEADER and
// #ALTA_END_HEADER), then one sample per line: inputs, values, and with
// '#VS 1' a half-width per channel or with '#VS 2' a lower and an upper
// bound per channel. Binary: the same header with '#FORMAT binary', then
// '#SAMPLE_COUNT' rows of inputs and values as IEEE-754 doubles. Header keys
// alta does not interpret are kept, in order, as metadata and written back;
// '#HISTORY' lines carry the stream's history. See format/SPEC.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "alta/io/fd_writer.h"
#include "alta/stream/sink.h"

namespace alta::io {

// Reads one dataset of ALTA text or binary data (told apart by
// '#FORMAT binary') from path ("-" for stdin) into sink. Throws DataError
// naming the line and the fix for anything malformed: no #DIM, a row with
// too few or too many numbers, a number that is not finite, bounds with
// lower > upper, an unknown #PARAM_IN.
void read_alta_data(const std::string& path, stream::SampleSink& sink);

// Writes one dataset as ALTA text, every number in the shortest form that
// reads back to the same double.
class AltaTextWriter : public stream::SampleSink {
 public:
  explicit AltaTextWriter(int fd, std::string name = "stdout");
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;

 private:
  FdWriter out_;
  stream::Header header_;
  int datasets_ = 0;
};

// Writes one dataset as ALTA binary data. Binary files cannot hold
// confidence intervals, so a dataset with bounds is refused. When the header
// does not announce its sample count, samples are spooled to an unlinked
// temporary file until the count is known, so memory stays bounded.
class AltaBinaryWriter : public stream::SampleSink {
 public:
  explicit AltaBinaryWriter(int fd, std::string name = "stdout");
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;

 private:
  void write_header(std::uint64_t count);
  FdWriter out_;
  stream::Header header_;
  std::uint64_t written_ = 0;
  int datasets_ = 0;
  int spool_fd_ = -1;
  std::unique_ptr<FdWriter> spool_;
};

}  // namespace alta::io
