// The frames a StreamReader hands to its handlers, opaque in reader.h:
// a model frame, for the model module's reader, and any frame as read,
// before it is interpreted, for the stream module's own observers (alta-dump
// prints every frame). Private: Cap'n Proto types stay out of public
// headers.
#pragma once

#include "alta/stream/reader.h"
#include "format/alta.capnp.h"

namespace alta::stream {

class ModelFrame {
 public:
  alta::wire::Model::Reader model;
};

class RawFrame {
 public:
  alta::wire::Frame::Reader frame;
};

}  // namespace alta::stream
