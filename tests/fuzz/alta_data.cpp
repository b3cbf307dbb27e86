// ALTA's data files, text and binary (alta::io::read_alta_data), read from
// a file as alta-read-text reads one. The reader promises finite numbers
// and ordered bounds; a dataset it accepts is written back as ALTA text
// (and, without bounds, as ALTA binary) and must read back the same: the
// writers' promise, and what users of alta-read-text | alta-write-text rely
// on.
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/alta_data_reader.h"
#include "alta/io/alta_data_writer.h"
#include "support.h"

namespace {

using alta::fuzz::fail;
using alta::fuzz::same_doubles;
using Dataset = alta::stream::SampleCollector::Dataset;

// Reads back what writer made of d and compares. A text file states no
// sample count, so the counts are left out of the comparison (the sink has
// checked that a stated count is the right one). A symmetric interval is
// written as its half-width, (upper - lower) / 2, from which the bounds read
// back are rounded anew: they are compared for asymmetric intervals only.
template <class Writer>
void round_trip(const Dataset& d, const char* form) {
  static alta::fuzz::MemoryFile copy("alta-fuzz-alta-data-copy");
  {
    Writer writer(copy.empty(), copy.path());
    alta::stream::Header h = d.header;
    h.sample_count = d.samples.size();
    alta::stream::copy_dataset(h, d.samples, writer);
    if constexpr (requires { writer.write(); }) writer.write();  // what it held back
  }
  alta::stream::SampleCollector again;
  alta::fuzz::CheckingSink sink({.finite = true, .ordered_bounds = true}, &again);
  try {
    alta::io::read_alta_data(copy.path(), sink);
  } catch (const alta::Error& e) {
    fail(std::string("ALTA ") + form + " written back does not read back: " + e.what());
  }
  const Dataset& r = again.datasets().at(0);
  alta::stream::Header a = d.header, b = r.header;
  a.sample_count.reset();
  b.sample_count.reset();
  if (!alta::fuzz::same_header(a, b))
    fail(std::string("ALTA ") + form + " written back reads back another header");
  if (!same_doubles(d.samples.inputs(), r.samples.inputs()) ||
      !same_doubles(d.samples.values(), r.samples.values()))
    fail(std::string("ALTA ") + form + " written back reads back other samples");
  if (d.header.confidence == alta::stream::Confidence::kAsymmetric &&
      (!same_doubles(d.samples.lower(), r.samples.lower()) ||
       !same_doubles(d.samples.upper(), r.samples.upper())))
    fail(std::string("ALTA ") + form + " written back reads back other bounds");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static alta::fuzz::MemoryFile input("alta-fuzz-alta-data");
  alta::stream::SampleCollector collected;
  alta::fuzz::CheckingSink sink({.finite = true, .ordered_bounds = true}, &collected);
  try {
    alta::io::read_alta_data(input.write(data, size), sink);
  } catch (const alta::Error&) {
    return 0;
  }
  alta::fuzz::keep(sink.checksum());
  if (collected.datasets().size() != 1 || !sink.closed())
    fail("ALTA data read as other than one finished dataset");
  const Dataset& d = collected.datasets()[0];
  round_trip<alta::io::AltaTextWriter>(d, "text");
  if (!d.header.has_bounds()) round_trip<alta::io::AltaBinaryWriter>(d, "binary");
  return 0;
}
