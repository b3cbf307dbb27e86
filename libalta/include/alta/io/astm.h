// ASTM E1392-96 text files: angle-resolved scatter measurements, the form
// of Cornell's gonioreflectometer database (ALTA's data_astm plugin).
//
// A file is "KEY value" header lines (LAB_NAME, SAMPLE_NAME, NUM_POINTS,
// ...) and blank lines up to a line "VARS name,name,...", which names the
// columns of the rows after it, one measurement per row. Columns are told
// by their names, in any order and case: the directions theta_i, phi_i
// (the light) and theta_s, phi_s (the view), or without phi_i the three
// angles of an isotropic measurement, the light at azimuth 0 (phi_i = 0)
// and phi_s the view's azimuth from it; then the values, all of one kind:
// R, G, B (rgb); X, Y, Z (xyz); one column per wavelength, "400nm",
// "412.5nm", ... (spectral, the wavelengths increasing); or a single BRDF
// column (luminance). Values are BRDFs, 1/sr. The standard gives no header key
// for the angles' unit, so the reader is told it; by default radians, as
// Cornell's files are.
//
// Samples are SPHERICAL_TL_PL_TV_PV: (theta_i, phi_i, theta_s, phi_s), the
// numbers of the file as they are (in radians; degrees are multiplied by
// pi / 180). Header lines are kept, in order, as metadata, after SAMPLE
// (from SAMPLE_NAME, or the file's name without its extension) and ORIGIN;
// but NUM_POINTS, which is checked against the rows and not kept (the
// stream counts its samples; a count kept would go stale in a clip).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "alta/io/angle_unit.h"
#include "alta/param/output.h"
#include "alta/stream/sink.h"

namespace alta::io {

// Lines longer than this are refused (a row of 4 angles and 4096 values
// takes far less), and so is a header longer than kMaxAstmHeaderBytes
// before its VARS line: a file without line ends, or without VARS, costs
// no more memory than that.
inline constexpr std::size_t kMaxAstmLineBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxAstmHeaderBytes = std::size_t{1} << 20;

struct AstmReadOptions {
  // The unit of the file's angles. Without one: radians, and a file with
  // an angle beyond 2 pi, which radians of a direction never need, is
  // refused as one in degrees. Told radians, the reader takes any angle.
  std::optional<AngleUnit> angle_unit;
};

struct AstmReadSummary {
  std::uint64_t rows = 0;
  std::optional<std::uint64_t> num_points;  // what NUM_POINTS said, if anything
  std::vector<std::string> columns;         // VARS, as written
  param::OutputKind output_kind = param::OutputKind::kUnspecified;
  int values = 0;             // value columns
  bool three_angles = false;  // no phi_i column: phi_i = 0
  AngleUnit angle_unit = AngleUnit::kRadians;
  // The largest absolute angle, as the file writes it (in its unit): a
  // file read as degrees whose angles all lie within 2 pi is likely in
  // radians, which alta-read-astm says.
  double largest_angle = 0;
};

// Reads an ASTM E1392 file (path "-" for stdin) as one dataset into sink,
// in blocks, whatever its size. Throws DataError naming the line (and the
// field) for anything malformed: no VARS line, a column name it does not
// know, value columns of two kinds, a row with too few or too many fields,
// a field that is not a finite number, an angle beyond 2 pi in a file of
// radians, a NUM_POINTS the rows do not match.
AstmReadSummary read_astm(const std::string& path, stream::SampleSink& sink,
                          const AstmReadOptions& options = {});

}  // namespace alta::io
