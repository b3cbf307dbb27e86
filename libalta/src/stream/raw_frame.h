// A frame as the reader read it, before it is interpreted, for the stream
// module's own observers (alta-dump prints every frame). Private: Cap'n
// Proto types stay out of public headers.
#pragma once

#include "alta/stream/reader.h"
#include "format/alta.capnp.h"

namespace alta::stream {

class RawFrame {
 public:
  alta::wire::Frame::Reader frame;
};

}  // namespace alta::stream
