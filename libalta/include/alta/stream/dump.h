// Every frame of a stream as text, for people and for debugging: the
// JSON of Cap'n Proto's codec (one frame per line), or Cap'n Proto's text
// form (as `capnp decode format/alta.capnp Frame` prints).
#pragma once

#include <functional>
#include <string>

namespace alta::stream {

enum class DumpFormat { kJson, kText };

// Reads the stream at path ("-" for stdin) to its end, passing each frame's
// text to out. The Close frames that end streams are checked and passed on
// only with with_close: without them, the dump of a model file is one JSON
// model, which reads back as a model. Throws as StreamReader does on bad
// or truncated input.
void dump_stream(const std::string& path, DumpFormat format, bool with_close,
                 const std::function<void(const std::string&)>& out);

}  // namespace alta::stream
