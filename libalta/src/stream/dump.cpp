#include "alta/stream/dump.h"

#include <capnp/compat/json.h>
#include <capnp/pretty-print.h>

#include "alta/stream/reader.h"
#include "stream/frames.h"

namespace alta::stream {

void dump_stream(const std::string& path, DumpFormat format, bool with_close,
                 const std::function<void(const std::string&)>& out) {
  StreamReader reader(path);
  capnp::JsonCodec codec;
  reader.set_frame_observer([&](const RawFrame& raw) {
    const auto frame = raw.frame;
    if (frame.isClose() && !with_close) return;
    if (format == DumpFormat::kJson) {
      out(std::string(codec.encode(frame).cStr()) + "\n");
    } else {
      out(std::string(kj::str(frame).cStr()) + "\n");
    }
  });
  Header h;
  SampleView v;
  while (reader.next_dataset(h))
    while (reader.next_chunk(v)) {
    }
}

}  // namespace alta::stream
