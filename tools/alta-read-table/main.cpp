// alta-read-table: a CSV, TSV or blank-separated table of measurements,
// told which columns hold what, as an alta stream.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/table.h"

namespace {

using alta::in_quotes;
using alta::UsageError;

struct Options {
  std::vector<std::string> columns;
  std::string param, lambda_unit = "nm", kind, units, delimiter, comment = "#";
  std::vector<std::string> select;
  bool degrees = false, radians = false;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option(
         "--columns", o.columns,
         "Which column holds what: NAME=COLUMN,... with coordinate names (theta_i, "
         "phi_i, theta_o, phi_o, or --param's), value (repeat for channels, or "
         "value=5-35), sigma (a value's standard deviation, one per value) and lambda; COLUMN "
         "a 1-based position or a header name; "
         "repeat to add")
      ->type_name("LIST")
      ->required()
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--param", o.param,
                 "Parametrization of the coordinates (default SPHERICAL_TL_PL_TV_PV; see "
                 "alta-reparam --list)")
      ->type_name("NAME");
  auto* degrees = app.add_flag("--degrees", o.degrees, "The table's angles are in degrees");
  app.add_flag("--radians", o.radians, "The table's angles are in radians")->excludes(degrees);
  app.add_option("--select", o.select,
                 "Keep the rows whose COLUMN holds VALUE (lambda=633 for the wavelength "
                 "column); repeat for several")
      ->type_name("COLUMN=VALUE")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--lambda-unit", o.lambda_unit, "Unit of the lambda column (default nm)")
      ->type_name("nm|um");
  app.add_option("--kind", o.kind,
                 "What the values are (default spectral with a lambda column, else unspecified)")
      ->type_name("rgb|xyz|luminance|spectral|unspecified");
  app.add_option("--units", o.units, "Units of the values (default unspecified)")
      ->type_name("per-steradian|per-steradian-cosine|energy|unspecified");
  app.add_option("--delimiter", o.delimiter,
                 "What separates fields (default: the first line's tab, comma or semicolon, "
                 "else blanks)")
      ->type_name("comma|tab|semicolon|blank");
  app.add_option("--comment", o.comment, "Characters that start a comment line (default #)")
      ->type_name("CHARS");
}

alta::io::TableReadOptions table_options(const Options& o) {
  alta::io::TableReadOptions t;
  if (!o.param.empty()) {
    const auto p = alta::param::parse_parametrization(o.param);
    if (!p) throw UsageError("unknown --param " + in_quotes(o.param) + "; see alta-reparam --list");
    t.parametrization = *p;
  }
  for (const auto& list : o.columns) alta::io::parse_table_columns(list, t);
  if (o.degrees) t.angle_unit = alta::io::AngleUnit::kDegrees;
  if (o.radians) t.angle_unit = alta::io::AngleUnit::kRadians;
  for (const auto& s : o.select) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--select takes COLUMN=VALUE, not " + in_quotes(s));
    t.select.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  const auto to_nm = alta::io::parse_wavelength_unit(o.lambda_unit);
  if (!to_nm) throw UsageError("--lambda-unit is nm or um, not " + in_quotes(o.lambda_unit));
  t.lambda_to_nm = *to_nm;
  if (!o.kind.empty()) {
    t.kind = alta::param::parse_output_kind(o.kind);
    if (!t.kind) throw UsageError("unknown --kind " + in_quotes(o.kind));
  }
  if (!o.units.empty()) {
    const auto u = alta::param::parse_units(o.units);
    if (!u) throw UsageError("unknown --units " + in_quotes(o.units));
    t.units = *u;
  }
  if (!o.delimiter.empty()) {
    const auto d = alta::io::parse_table_delimiter(o.delimiter);
    if (!d)
      throw UsageError("--delimiter is comma, tab, semicolon or blank, not " +
                       in_quotes(o.delimiter));
    t.delimiter = *d;
  }
  t.comment = o.comment;
  return t;
}

void run(alta::cli::Tool& tool, const Options& o) {
  const auto options = table_options(o);
  const auto s = alta::io::read_table(tool.input_path(), tool.output(), options);
  if (options.angle_unit)
    if (const auto doubt =
            alta::io::angle_unit_doubt(s.largest_angle, *options.angle_unit, "the table");
        !doubt.empty())
      tool.warn(doubt);
  tool.verbose(alta::io::describe(s));
  if (s.flipped)
    tool.verbose("read " + std::to_string(s.flipped) +
                 (s.flipped == 1 ? " negative polar angle as the direction it means"
                                 : " negative polar angles as the directions they mean") +
                 ": (-theta, phi) is (theta, phi + 180 deg)");
  if (!s.wavelengths.empty())
    tool.verbose("wrote " + std::to_string(s.wavelengths.size()) + " datasets, one per wavelength");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-read-table",
                       "Read a CSV, TSV or blank-separated table of measurements as an alta "
                       "stream",
                       alta::cli::InputKind::kFile);
  Options options;
  add_options(tool.app(), options);
  tool.set_field_names({{"columns", "--columns"},
                        {"angle_unit", "--degrees or --radians"},
                        {"kind", "--kind"},
                        {"parametrization", "--param"},
                        {"comment", "--comment"},
                        {"lambda_to_nm", "--lambda-unit"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
