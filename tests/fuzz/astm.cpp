// ASTM E1392 text files (alta::io::read_astm), read from a file as
// alta-read-astm reads one. The first byte of an input chooses the unit of
// the angles, the rest is the file:
//
//   byte % 3:  0 none (radians, angles beyond 2 pi refused), 1 radians
//              (alta-read-astm --radians), 2 degrees (--degrees).
//
// The reader promises one finished dataset of SPHERICAL_TL_PL_TV_PV
// samples, its values of the kind, number and wavelengths its summary
// reports; finite numbers; as many samples as rows, and as NUM_POINTS says
// when the file has it; phi_i = 0 for three angles; and, told no unit, no
// angle beyond 2 pi (and its slack). What it reads is written as an alta
// stream and as ALTA text (what alta-read-astm and alta-write-text make of
// it), and each must read back the same: the file's header lines hold any
// bytes, which the writers must carry.
//
// Seeds (corpus/astm/): the options byte, then a file laid out as Cornell's
// are, and small files of each layout the reader tells apart.
#include "alta/io/astm.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/alta_data_reader.h"
#include "alta/io/alta_data_writer.h"
#include "alta/stream/reader.h"
#include "alta/stream/writer.h"
#include "support.h"

namespace {

using alta::fuzz::fail;
using alta::fuzz::same_doubles;
using Dataset = alta::stream::SampleCollector::Dataset;

void same_dataset(const Dataset& d, const Dataset& r, const std::string& how) {
  if (!alta::fuzz::same_header(d.header, r.header)) fail(how + " reads back another header");
  if (!same_doubles(d.samples.inputs(), r.samples.inputs()) ||
      !same_doubles(d.samples.values(), r.samples.values()))
    fail(how + " reads back other samples");
}

void through_a_stream(const Dataset& d) {
  static alta::fuzz::MemoryFile copy("alta-fuzz-astm-stream");
  {
    alta::stream::StreamWriter writer(copy.empty());
    alta::stream::copy_dataset(d.header, d.samples, writer);
    writer.close();
  }
  alta::stream::SampleCollector again;
  try {
    alta::stream::StreamReader reader(copy.path());
    alta::stream::copy_datasets(reader, again);
  } catch (const alta::Error& e) {
    fail(std::string("an ASTM file's stream does not read back: ") + e.what());
  }
  if (again.datasets().size() != 1) fail("an ASTM file's stream reads back other datasets");
  same_dataset(d, again.datasets()[0], "an ASTM file's stream");
}

void through_alta_text(const Dataset& d) {
  static alta::fuzz::MemoryFile copy("alta-fuzz-astm-text");
  {
    alta::io::AltaTextWriter writer(copy.empty(), copy.path());
    alta::stream::copy_dataset(d.header, d.samples, writer);
  }
  alta::stream::SampleCollector again;
  try {
    alta::io::read_alta_data(copy.path(), again);
  } catch (const alta::Error& e) {
    fail(std::string("an ASTM file written as ALTA text does not read back: ") + e.what());
  }
  same_dataset(d, again.datasets().at(0), "an ASTM file written as ALTA text");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static alta::fuzz::MemoryFile input("alta-fuzz-astm");
  alta::io::AstmReadOptions options;
  if (data[0] % 3 == 1) options.angle_unit = alta::io::AngleUnit::kRadians;
  if (data[0] % 3 == 2) options.angle_unit = alta::io::AngleUnit::kDegrees;
  alta::stream::SampleCollector collected;
  alta::fuzz::CheckingSink sink({.finite = true}, &collected);
  alta::io::AstmReadSummary s;
  try {
    s = alta::io::read_astm(input.write(data + 1, size - 1), sink, options);
  } catch (const alta::Error&) {
    return 0;
  }
  alta::fuzz::keep(sink.checksum());
  if (collected.datasets().size() != 1 || !sink.closed())
    fail("an ASTM file read as other than one finished dataset");
  const Dataset& d = collected.datasets()[0];
  const alta::stream::Header& h = d.header;
  if (h.parametrization != alta::param::Parametrization::kSphericalTlPlTvPv || h.dim_in != 4)
    fail("an ASTM file read in another parametrization than SPHERICAL_TL_PL_TV_PV");
  if (h.dim_out != s.values || h.output_kind != s.output_kind ||
      h.units != alta::param::Units::kPerSteradian)
    fail("an ASTM file's header is not what its summary says");
  if (h.output_kind == alta::param::OutputKind::kSpectral) {
    for (std::size_t k = 1; k < h.wavelengths.size(); ++k)
      if (!(h.wavelengths[k] > h.wavelengths[k - 1])) fail("wavelengths that do not increase");
  }
  if (s.rows != sink.samples() || d.samples.size() != sink.samples())
    fail("an ASTM file's samples are not its rows");
  if (s.num_points && *s.num_points != s.rows) fail("an ASTM file read with rows not NUM_POINTS");
  if (s.columns.size() != static_cast<std::size_t>(s.values + (s.three_angles ? 3 : 4)))
    fail("an ASTM file's columns are not its angles and values");
  const std::vector<double>& in = d.samples.inputs();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (s.three_angles && i % 4 == 1 && in[i] != 0) fail("three angles with phi_i other than 0");
    if (!options.angle_unit && std::abs(in[i]) > 2 * std::numbers::pi + 1e-3)
      fail("an angle beyond 2 pi in a file of radians");
  }
  through_a_stream(d);
  through_alta_text(d);
  return 0;
}
