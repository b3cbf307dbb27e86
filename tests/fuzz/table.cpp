// Tables of measurements (alta::io::read_table), read from a file as
// alta-read-table reads one. The first byte of an input chooses how the
// reader is told to read it, the rest is the table:
//
//   byte % 4:  0 spherical by position: theta_i=1,theta_o=2,value=3,
//              degrees; 1 by name with a header row: theta_i=ti,phi_i=pi,
//              theta_o=to,phi_o=po,value=f, radians; 2 RUSIN_TH_TD_PD's
//              coordinates and an rgb run value=4-6, radians; 3 a lambda
//              column, theta_i=1,theta_o=2,lambda=3,value=4, degrees.
//   byte / 4 % 4: the delimiter: guessed, comma, tab, blanks.
//   byte / 16 % 2: with --select 3=1 (lambda=1 for layout 3).
//   byte / 32 % 2: with the next column(s) the values' sigmas (sigma=4,
//              sigma=s, sigma=7-9, sigma=5).
//
// The reader promises finished datasets only, one (or, with a lambda
// column, one per wavelength its summary lists, in that order, each
// spectral at that wavelength); as many samples in all as the rows it
// selected; finite numbers; non-negative polar angles in
// SPHERICAL_TL_PL_TV_PV, its azimuths within [0, 2 pi] after a flip. What
// it reads is written as an alta stream and as ALTA text and must read
// back the same: comment lines become metadata, which carries any bytes.
// With sigmas, every sample has bounds around its value, and none without.
//
// Seeds (corpus/table/): small tables of each layout.
#include "alta/io/table.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "round_trip.h"
#include "support.h"

namespace {

using alta::fuzz::fail;

alta::io::TableReadOptions options_of(std::uint8_t byte) {
  alta::io::TableReadOptions o;
  const int layout = byte % 4;
  if (layout == 2) o.parametrization = alta::param::Parametrization::kRusinThTdPd;
  static const char* const kColumns[] = {
      "theta_i=1,theta_o=2,value=3", "theta_i=ti,phi_i=pi,theta_o=to,phi_o=po,value=f",
      "theta_h=1,theta_d=2,phi_d=3,value=4-6", "theta_i=1,theta_o=2,lambda=3,value=4"};
  alta::io::parse_table_columns(kColumns[layout], o);
  static const char* const kSigmas[] = {"sigma=4", "sigma=s", "sigma=7-9", "sigma=5"};
  if (byte / 32 % 2) alta::io::parse_table_columns(kSigmas[layout], o);
  o.angle_unit =
      layout == 0 || layout == 3 ? alta::io::AngleUnit::kDegrees : alta::io::AngleUnit::kRadians;
  if (layout == 2) o.kind = alta::param::OutputKind::kRgb;
  static const char kDelimiters[] = {0, ',', '\t', ' '};
  o.delimiter = kDelimiters[byte / 4 % 4];
  if (byte / 16 % 2) o.select = {{layout == 3 ? "lambda" : "3", "1"}};
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static alta::fuzz::MemoryFile input("alta-fuzz-table");
  const alta::io::TableReadOptions options = options_of(data[0]);
  alta::stream::SampleCollector collected;
  alta::fuzz::CheckingSink sink({.finite = true}, &collected);
  alta::io::TableReadSummary s;
  try {
    s = alta::io::read_table(input.write(data + 1, size - 1), sink, options);
  } catch (const alta::Error&) {
    return 0;
  }
  alta::fuzz::keep(sink.checksum());
  const auto& d = collected.datasets();
  if (!sink.closed() || d.empty()) fail("a table read as no finished dataset");
  if (options.lambda) {
    if (d.size() != s.wavelengths.size()) fail("a table's datasets are not its wavelengths");
    for (std::size_t k = 0; k < d.size(); ++k)
      if (d[k].header.wavelengths != std::vector<double>{s.wavelengths[k]} ||
          d[k].header.output_kind != alta::param::OutputKind::kSpectral)
        fail("a wavelength's dataset is not spectral at that wavelength");
  } else if (d.size() != 1) {
    fail("a table without a lambda column read as several datasets");
  }
  std::size_t samples = 0;
  for (const auto& one : d) {
    samples += one.samples.size();
    if (one.header.has_bounds() != !options.sigmas.empty() ||
        one.samples.has_bounds() != !options.sigmas.empty())
      fail("a table's samples have bounds without sigma columns, or none with them");
    const auto& y = one.samples.values();
    for (std::size_t i = 0; i < one.samples.lower().size(); ++i)
      if (!(one.samples.lower()[i] <= y[i] && y[i] <= one.samples.upper()[i]))
        fail("a value outside its value +- sigma");
    if (one.header.parametrization != options.parametrization)
      fail("a table read in another parametrization than it was told");
    if (options.parametrization != alta::param::Parametrization::kSphericalTlPlTvPv) continue;
    const auto& in = one.samples.inputs();
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (i % 2 == 0 && in[i] < 0) fail("a negative polar angle left as it was");
      if (i % 2 == 1 && options.coordinates.size() == 2 &&
          !(in[i] == 0 || in[i] == std::numbers::pi))
        fail("an azimuth without a column other than 0 or pi");
    }
  }
  // (The checking sink counts the samples of its last dataset only.)
  if (samples != s.selected || sink.datasets() != static_cast<int>(d.size()) || s.selected > s.rows)
    fail("a table's samples are not its selected rows");
  alta::fuzz::check_through_a_stream(d, "a table");
  alta::fuzz::check_through_alta_text(d, "a table");
  return 0;
}
