#include "alta/stream/dump.h"

#include <capnp/compat/json.h>
#include <capnp/pretty-print.h>

#include "alta/stream/reader.h"
#include "stream/frames.h"
#include "util/text.h"

namespace alta::stream {
namespace {

// s with each byte that starts no well-formed UTF-8 sequence replaced by
// U+FFFD: JSON text is UTF-8, and the codec copies Text fields as they are.
std::string valid_utf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = util::utf8_length(s, i);
    if (n == 0) {
      out += "\xef\xbf\xbd";
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace

void dump_stream(const std::string& path, DumpFormat format, bool with_close,
                 const std::function<void(const std::string&)>& out) {
  StreamReader reader(path);
  capnp::JsonCodec codec;
  reader.set_frame_observer([&](const RawFrame& raw) {
    const auto frame = raw.frame;
    if (frame.isClose() && !with_close) return;
    if (format == DumpFormat::kJson) {
      out(valid_utf8(std::string(codec.encode(frame).cStr())) + "\n");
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
