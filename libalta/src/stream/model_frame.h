// The content of a model frame, for the model module's reader. Private:
// Cap'n Proto types stay out of public headers.
#pragma once

#include "alta/stream/reader.h"
#include "format/alta.capnp.h"

namespace alta::stream {

class ModelFrame {
 public:
  alta::wire::Model::Reader model;
};

}  // namespace alta::stream
