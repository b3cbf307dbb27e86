// RGL tensor files (alta::io::read_rgl and RglBsdf), read from a file as
// alta-read-rgl reads one. The first byte of an input chooses the options,
// the rest is the file:
//
//   byte % 4:      the values: auto, rgb, spectral, luminance
//   byte / 4 % 4:  the valid mask: auto, as-is, inverted, ignore
//
// The reader promises one finished dataset of SPHERICAL_TL_PL_TV_PV
// samples, its values of the kind and number its summary reports, finite
// numbers; as many samples as the summary says, those and the points it
// dropped making every incident node's grid; theta_o within [0, pi/2). The BSDF of a file that
// reads evaluates at a few directions to finite values, zero below the horizon.
//
// Seeds (corpus/rgl/): the options byte, then small tensor files of
// make-rgl.py's kinds (isotropic, spectral, anisotropic; cut, another
// magic, a field beyond the end, an overflowing shape, another type, a
// missing field, a NaN).
#include "alta/io/rgl.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/tensor_file.h"
#include "support.h"

namespace {

using alta::fuzz::fail;

void evaluate(const std::uint8_t* data, std::size_t size, alta::io::RglValues values) {
  const auto file =
      alta::io::TensorFile::parse("fuzz", std::vector<unsigned char>(data, data + size));
  const alta::io::RglBsdf f(file, values);
  std::vector<double> out(static_cast<std::size_t>(f.channels()));
  const double dirs[][6] = {{0, 0, 1, 0, 0, 1},
                            {0.5, 0.1, 0.86, -0.3, 0.2, 0.93},
                            {-0.7, 0.7, 0.1, 0.2, -0.9, 0.39},
                            {0.6, 0, 0.8, 0.6, 0, -0.8}};
  for (const auto& d : dirs) {
    f.eval(d, d + 3, out.data());
    for (double v : out) {
      // A value may overflow (the reader says so when it writes one); it
      // is never NaN, and zero below the horizon.
      if (std::isnan(v)) fail("the RGL BSDF is NaN");
      if (d[5] < 0 && v != 0) fail("the RGL BSDF is not zero below the horizon");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static alta::fuzz::MemoryFile input("alta-fuzz-rgl");
  const auto values = static_cast<alta::io::RglValues>(data[0] % 4);
  const auto valid = static_cast<alta::io::RglValidMask>(data[0] / 4 % 4);
  alta::stream::SampleCollector collected;
  alta::fuzz::CheckingSink sink({.finite = true}, &collected);
  alta::io::RglReadSummary s;
  try {
    s = alta::io::read_rgl(input.write(data + 1, size - 1), sink, {values, valid});
  } catch (const alta::Error&) {
    return 0;
  }
  alta::fuzz::keep(sink.checksum());
  if (collected.datasets().size() != 1 || !sink.closed())
    fail("an RGL file read as other than one finished dataset");
  const auto& d = collected.datasets()[0];
  const auto& h = d.header;
  if (h.parametrization != alta::param::Parametrization::kSphericalTlPlTvPv || h.dim_in != 4)
    fail("an RGL file read in another parametrization than SPHERICAL_TL_PL_TV_PV");
  if (h.dim_out != s.channels || h.output_kind != s.output_kind ||
      h.units != alta::param::Units::kPerSteradian)
    fail("an RGL file's header is not what its summary says");
  if (s.samples != sink.samples() || d.samples.size() != s.samples)
    fail("an RGL file's samples are not what its summary says");
  if (s.samples + s.below_horizon + s.masked != static_cast<std::uint64_t>(s.incident) *
                                                    static_cast<std::uint64_t>(s.grid_width) *
                                                    static_cast<std::uint64_t>(s.grid_height))
    fail("an RGL file's samples and dropped points are not its grids");
  const auto& in = d.samples.inputs();
  for (std::size_t i = 0; i + 3 < in.size(); i += 4)
    if (!(in[i + 2] >= 0 && in[i + 2] < std::numbers::pi / 2)) fail("a view below the horizon");
  try {
    evaluate(data + 1, size - 1, values);
  } catch (const alta::Error& e) {
    fail(std::string("an RGL file that reads does not evaluate: ") + e.what());
  }
  return 0;
}
