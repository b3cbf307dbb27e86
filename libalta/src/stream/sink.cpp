#include "alta/stream/sink.h"

#include "alta/error.h"
#include "alta/stream/reader.h"

namespace alta::stream {

void SampleCollector::begin(const Header& header) {
  datasets_.push_back({header, SampleBlock(header.dim_in, header.dim_out, header.has_bounds())});
}

void SampleCollector::append(const SampleView& v) {
  if (datasets_.empty()) throw Error(ExitCode::kInternal, "internal: append before begin");
  datasets_.back().samples.append(v);
}

int copy_datasets(StreamReader& reader, SampleSink& sink) {
  int n = 0;
  Header h;
  while (reader.next_dataset(h)) {
    sink.begin(h);
    SampleView v;
    while (reader.next_chunk(v)) sink.append(v);
    sink.finish();
    ++n;
  }
  return n;
}

}  // namespace alta::stream
