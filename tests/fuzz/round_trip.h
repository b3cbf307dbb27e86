// What the text readers' targets check of every dataset they read: written
// as an alta stream and as ALTA text (what alta-read-X | alta-write-text
// makes of it), it reads back the same, header and samples bit for bit.
// `what` names the input in the finding ("an ASTM file", "a table").
#pragma once

#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/alta_data_reader.h"
#include "alta/io/alta_data_writer.h"
#include "alta/stream/reader.h"
#include "alta/stream/writer.h"
#include "support.h"

namespace alta::fuzz {

using Dataset = stream::SampleCollector::Dataset;

inline void same_datasets(const std::vector<Dataset>& a, const std::vector<Dataset>& b,
                          const std::string& how) {
  if (a.size() != b.size()) fail(how + " reads back another number of datasets");
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!same_header(a[k].header, b[k].header)) fail(how + " reads back another header");
    if (!same_doubles(a[k].samples.inputs(), b[k].samples.inputs()) ||
        !same_doubles(a[k].samples.values(), b[k].samples.values()))
      fail(how + " reads back other samples");
  }
}

// Every dataset, in one stream.
inline void check_through_a_stream(const std::vector<Dataset>& d, const std::string& what) {
  static MemoryFile copy("alta-fuzz-round-trip-stream");
  {
    stream::StreamWriter writer(copy.empty());
    for (const auto& one : d) stream::copy_dataset(one.header, one.samples, writer);
    writer.close();
  }
  stream::SampleCollector again;
  try {
    stream::StreamReader reader(copy.path());
    stream::copy_datasets(reader, again);
  } catch (const Error& e) {
    fail(what + "'s stream does not read back: " + e.what());
  }
  same_datasets(d, again.datasets(), what + "'s stream");
}

// Each dataset, as a file of ALTA text of its own.
inline void check_through_alta_text(const std::vector<Dataset>& d, const std::string& what) {
  static MemoryFile copy("alta-fuzz-round-trip-text");
  for (const auto& one : d) {
    {
      io::AltaTextWriter writer(copy.empty(), copy.path());
      stream::copy_dataset(one.header, one.samples, writer);
    }
    stream::SampleCollector again;
    try {
      io::read_alta_data(copy.path(), again);
    } catch (const Error& e) {
      fail(what + " written as ALTA text does not read back: " + e.what());
    }
    same_datasets({one}, again.datasets(), what + " written as ALTA text");
  }
}

}  // namespace alta::fuzz
