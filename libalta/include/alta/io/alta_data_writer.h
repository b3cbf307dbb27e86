// Writing ALTA's data files, text and binary (alta_data_reader.h describes the
// format): a stream's dataset becomes the header lines, then its samples,
// so that read_alta_data gives back the same dataset.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "alta/io/fd_writer.h"
#include "alta/stream/sink.h"

namespace alta::io {

// Writes one dataset as ALTA text, every number in the shortest form that
// reads back to the same double. Like every writer it refuses what its
// reader refuses (stream/sample_check.h): nan, inf, inverted bounds. Text
// has no count of its samples and no end marker: what an upstream failure
// after the dataset's end leaves on a pipe reads as whole, so a tool that
// must not leave it writes to a file that appears only on success.
class AltaTextWriter : public stream::SampleSink {
 public:
  explicit AltaTextWriter(int fd, std::string name = "stdout");
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;

 private:
  FdWriter out_;
  stream::Header header_;
  std::uint64_t written_ = 0;
  int datasets_ = 0;
};

// Writes one dataset as ALTA binary data. Binary files cannot hold
// confidence intervals, so a dataset with bounds is refused; the message
// names the setting that chose binary over text as field("binary"). When
// the header does not announce its sample count, samples are spooled to an
// unlinked temporary file until the count is known, so memory stays
// bounded. The last sample is held back until write(): a tool calls it
// once its input has ended as a stream must (its closing frame read), so
// that an upstream failure after the dataset's end leaves a file short of
// its #SAMPLE_COUNT, which readers refuse, never a whole one.
class AltaBinaryWriter : public stream::SampleSink {
 public:
  explicit AltaBinaryWriter(int fd, std::string name = "stdout");
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;
  // Writes the sample finish() held back. Throws DataError when the
  // dataset is not finished.
  void write();

 private:
  void write_header(std::uint64_t count);
  FdWriter out_;
  stream::Header header_;
  std::uint64_t written_ = 0;
  int datasets_ = 0;
  int spool_fd_ = -1;
  std::unique_ptr<FdWriter> spool_;
  std::string last_;  // the last sample's bytes, held back
  bool finished_ = false;
};

}  // namespace alta::io
