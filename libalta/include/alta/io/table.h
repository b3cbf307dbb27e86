// Tables of measurements in delimited text: the CSV, TSV and blank-separated
// files that optics labs and scripts write, one measurement per row.
//
// Such a file says nothing of what its columns are, so the reader is told:
// which column holds each coordinate of a parametrization (by default the
// four angles of SPHERICAL_TL_PL_TV_PV, the light's theta_i and phi_i, the
// view's theta_o and phi_o), which hold the values (one column per
// channel), and, optionally, which holds a wavelength. Columns are named by
// their 1-based position or by the name a header row gives them. The
// angles' unit is told too: a table has no way to say it.
//
// The file's first line that is neither blank nor a comment is a header
// row when one of its fields is not a number; without one, the last
// comment line before the rows names the columns if it has as many fields
// as they do ("# theta_i phi_i theta_o value"). Comment lines before the
// rows are kept as COMMENT metadata (up to kMaxTableHeaderBytes); later
// ones are skipped. Fields are separated by tabs, commas or semicolons (the
// first of them a line holds) or by runs of blanks; a field may be quoted
// ("..." with "" for a quote).
//
// Lab files measured in a plane write the view on the far side of the
// normal as a negative polar angle (theta_o = -30 deg at phi_o = 0): a
// negative theta in SPHERICAL_TL_PL_TV_PV is read as the direction it
// means, (|theta|, phi + pi), and counted in the summary.
//
// With sigma columns (a standard deviation per value), each sample has the
// interval value +- sigma per channel.
//
// With a wavelength column, each wavelength is a dataset of its own (one
// value column, spectral, the header's one wavelength in nanometres), in
// the order the wavelengths first appear, unless a selection keeps one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "alta/io/angle_unit.h"
#include "alta/param/output.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"

namespace alta::io {

// A dataset per wavelength costs more than a row: a lambda column of more
// distinct values than this (not a spectrometer's) is refused.
inline constexpr std::size_t kMaxTableWavelengths = 65536;
inline constexpr std::size_t kMaxTableLineBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxTableHeaderBytes = std::size_t{1} << 20;

// A column of the table: a 1-based position ("3") or a header name
// (matched case-insensitively).
using ColumnRef = std::string;

// Keeps the rows whose column holds value: equal as numbers (to 1e-9
// relative) when both are numbers, else equal as text.
struct RowSelection {
  ColumnRef column;  // or "lambda", the wavelength column
  std::string value;
};

struct TableReadOptions {
  param::Parametrization parametrization = param::Parametrization::kSphericalTlPlTvPv;
  // Coordinate index of the parametrization -> column. Every coordinate is
  // needed, but for SPHERICAL_TL_PL_TV_PV's azimuths, 0 without a column.
  std::vector<std::pair<int, ColumnRef>> coordinates;
  std::vector<ColumnRef> values;  // one per channel, at least one
  // The values' standard deviations, one per value column or none: each
  // sample's interval is its value +- sigma (a symmetric confidence
  // interval, what alta-fit --weights intervals weighs by).
  std::vector<ColumnRef> sigmas;
  std::optional<ColumnRef> lambda;  // the wavelength column
  double lambda_to_nm = 1;          // the factor from its unit to nanometres
  std::vector<RowSelection> select;
  // Required when a coordinate is an angle: tables do not say their unit.
  std::optional<AngleUnit> angle_unit;
  // Spectral by default with a wavelength column, else unspecified.
  std::optional<param::OutputKind> kind;
  param::Units units = param::Units::kUnspecified;
  // 0: the first line's tab, comma or semicolon, else blanks. ' ' means
  // runs of blanks.
  char delimiter = 0;
  std::string comment = "#";  // characters that start a comment line
};

// Fills options' columns from a list "name=column,...": the
// parametrization's coordinate names (and, for SPHERICAL_TL_PL_TV_PV,
// theta_i, phi_i, theta_o, phi_o, theta_r, phi_r, theta_s, phi_s),
// "value" (repeated for more channels; "value=5-7" for a run of
// positions), "sigma" (likewise, one per value) and "lambda". Throws
// UsageError naming the field "columns".
void parse_table_columns(std::string_view spec, TableReadOptions& options);

struct TableReadSummary {
  std::uint64_t rows = 0;      // rows of numbers read
  std::uint64_t selected = 0;  // rows kept by the selections (all without any)
  std::uint64_t comment_lines = 0;
  std::uint64_t flipped = 0;  // negative polar angles read as their direction
  char delimiter = ' ';
  bool header_row = false;           // the first line names the columns
  bool names_from_comment = false;   // the last comment line before the rows does
  std::vector<std::string> names;    // the columns' names, if any
  std::vector<double> wavelengths;   // nanometres, one per dataset
  std::vector<std::string> mapping;  // "theta_l=1 (ti)", ...
  // The largest absolute angle as written (in the table's unit), for a
  // check that the unit said is plausible.
  double largest_angle = 0;
};

// "commas", "tabs", "semicolons", "blanks".
std::string table_delimiter_name(char delimiter);
// The delimiter a name stands for: comma, tab, semicolon, blank (runs of
// blanks, ' '); nothing for another name.
std::optional<char> parse_table_delimiter(std::string_view name);
// The factor from a wavelength unit to nanometres: nm 1, um (or µm) 1000.
std::optional<double> parse_wavelength_unit(std::string_view name);

// What read_table read, in a line: the rows, the header row, the
// separator, what each column was read as.
std::string describe(const TableReadSummary& summary);

// Reads a table (path "-" for stdin) into sink: one dataset, or one per
// wavelength. Throws UsageError for options the table does not fit (a
// column it does not have, a coordinate without a column, no angle unit)
// and DataError naming the line and the field for a row that is not one
// (too few fields, a field that is not a finite number), and for a table
// with no row left.
TableReadSummary read_table(const std::string& path, stream::SampleSink& sink,
                            const TableReadOptions& options);

}  // namespace alta::io
