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
#include "round_trip.h"
#include "support.h"

namespace {

using alta::fuzz::fail;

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
  const alta::fuzz::Dataset& d = collected.datasets()[0];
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
  const auto& in = d.samples.inputs();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (s.three_angles && i % 4 == 1 && in[i] != 0) fail("three angles with phi_i other than 0");
    if (!options.angle_unit && std::abs(in[i]) > 2 * std::numbers::pi + 1e-3)
      fail("an angle beyond 2 pi in a file of radians");
  }
  alta::fuzz::check_through_a_stream({d}, "an ASTM file");
  alta::fuzz::check_through_alta_text({d}, "an ASTM file");
  return 0;
}
