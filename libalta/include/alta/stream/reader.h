// Reading an alta stream: datasets of header, chunks, end.
//
// A StreamReader reads from a regular file by mapping it (pages already
// consumed are released, so memory stays bounded whatever the file's size)
// and from a pipe or terminal through one buffered stream. Before parsing
// anything it checks that the bytes look like an alta stream, and when they
// do not, says what they look like instead ("it looks like ALTA text, try
// alta-read-text"). A dataset whose End frame is missing, or whose count
// disagrees with its chunks, is reported as truncated.
//
//   StreamReader in("-");
//   Header h;
//   while (in.next_dataset(h)) {
//     SampleView v;
//     while (in.next_chunk(v)) { ... }
//   }
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "alta/stream/header.h"
#include "alta/stream/samples.h"

namespace alta::stream {

// A model frame, opaque here: alta::model reads its content.
class ModelFrame;
// Any frame as read, opaque here: the stream module's dump reads it.
class RawFrame;

class StreamReader {
 public:
  // path "-" reads standard input. Throws NoInputError when the file cannot
  // be opened.
  explicit StreamReader(const std::string& path);
  // Reads a stream already in memory (bytes are copied), named `name` in
  // messages: for readers that must see their whole input before they
  // know what it is.
  struct Bytes {
    std::string name;
    std::string_view bytes;
  };
  explicit StreamReader(const Bytes& input);
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  // Reads the next dataset's header. Returns false at the end of the stream.
  // Throws DataError when the input is not an alta stream, when a header is
  // invalid, or when the previous dataset was not read to its End.
  bool next_dataset(Header& header);

  // Reads the next chunk of the current dataset into view, which stays valid
  // until the next call on this reader. Returns false after the dataset's End
  // frame, having checked its count. Throws DataError on a truncated stream.
  bool next_chunk(SampleView& view);

  // Name of the input for messages: the path, or "stdin".
  const std::string& name() const;
  // Samples read so far in the current dataset.
  std::uint64_t samples_read() const;
  // Model frames skipped so far.
  std::uint64_t models_skipped() const;

  // Called with a message for things worth a warning (frames of a kind
  // this alta does not know are skipped). By default they are dropped.
  void set_warning_handler(std::function<void(const std::string&)> handler);

  // Called with every model frame; without a handler they are skipped.
  void set_model_handler(std::function<void(const ModelFrame&)> handler);

  // Called with every frame as it is read, before the reader interprets
  // it (alta-dump prints them all).
  void set_frame_observer(std::function<void(const RawFrame&)> observer);

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace alta::stream
