// alta-slice: the samples of a dataset on a plane where some coordinates of
// a parametrization are fixed, as a 2-D dataset.
#include <iostream>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/slice.h"

namespace {

using alta::param::CoordinateKind;

struct Options {
  std::string param, tolerance;
  std::vector<std::string> fix;
  bool list = false;
};

std::string names_of(alta::param::Parametrization p, const std::vector<int>& which) {
  std::string s;
  for (int k : which) {
    if (!s.empty()) s += ',';
    s += alta::param::coordinates(p)[static_cast<std::size_t>(k)].name;
  }
  return s;
}

void list_planes() {
  for (const auto& plane : alta::filter::slice_planes())
    std::cout << alta::param::name(plane.source) << '\t' << names_of(plane.source, plane.fixed)
              << '\t' << alta::param::name(plane.target) << '\t'
              << alta::filter::plane_text(plane.source, plane.fixed, plane.canonical) << '\n';
}

alta::filter::SliceOptions slice_options(const Options& o) {
  alta::filter::SliceOptions s;
  if (o.param.empty()) throw alta::UsageError("--param NAME is required (see --list)");
  const auto p = alta::param::parse_parametrization(o.param);
  if (!p || !alta::param::is_directional(*p))
    throw alta::UsageError("unknown --param " + alta::in_quotes(o.param) +
                           "; 'alta-slice --list' lists the planes");
  s.parametrization = *p;
  if (o.fix.empty()) throw alta::UsageError("--fix NAME=VALUE is required, e.g. --fix phi_d=90deg");
  for (const auto& item : o.fix) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw alta::UsageError("--fix takes NAME=VALUE, not " + alta::in_quotes(item));
    const std::string name = item.substr(0, eq);
    const auto k = alta::param::find_coordinate(*p, name);
    if (!k) {
      std::string known;
      for (const auto& c : alta::param::coordinates(*p))
        known += (known.empty() ? "" : ", ") + std::string(c.name);
      throw alta::UsageError(std::string(alta::param::name(*p)) + " has no coordinate " +
                             alta::in_quotes(name) + "; its coordinates are " + known);
    }
    const auto kind = alta::param::coordinates(*p)[static_cast<std::size_t>(*k)].kind;
    s.fixed.push_back(*k);
    s.values.push_back(
        alta::filter::parse_coordinate_value(item.substr(eq + 1), kind, "--fix " + name));
  }
  if (!o.tolerance.empty()) {
    // One tolerance for every fixed coordinate: in radians for angles
    // unless it says deg.
    const bool degrees = o.tolerance.ends_with("deg");
    s.tolerance = alta::filter::parse_coordinate_value(
        o.tolerance, degrees ? CoordinateKind::kAngle : CoordinateKind::kNumber, "--tolerance");
  }
  return s;
}

void run(alta::cli::Tool& tool, const Options& o) {
  if (o.list) {
    if (tool.app().count("--output"))
      throw alta::UsageError("--list prints to standard output and takes no --output");
    return list_planes();
  }
  alta::filter::SliceFilter slice(slice_options(o), tool.output());
  if (alta::stream::copy_datasets(tool.input_stream(), slice) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  if (const std::string note = slice.note(); !note.empty()) tool.warn(note);
  tool.verbose("kept " + std::to_string(slice.kept()) + " samples on the plane " +
               slice.plane_text() + ", dropped " + std::to_string(slice.dropped()) + " off it");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-slice", "Keep the samples on a plane of fixed coordinates, in 2-D");
  Options options;
  auto& app = tool.app();
  app.add_option("--param", options.param,
                 "Parametrization whose coordinates are fixed (e.g. RUSIN_TH_TD_PD)")
      ->type_name("NAME");
  app.add_option("--fix", options.fix,
                 "A fixed coordinate and its value, angles with their unit (phi_d=90deg, "
                 "phi_d=1.5708rad); repeat for several")
      ->type_name("NAME=VALUE")
      ->delimiter(',')
      // One value per --fix, so that the input FILE after it stays a file.
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--tolerance", options.tolerance,
                 "Largest distance from the plane of a sample kept (default 1e-6; radians for "
                 "angles, or 0.5deg)")
      ->type_name("X");
  app.add_flag("--list", options.list,
               "List the planes: parametrization, fixed coordinates, the 2-D parametrization "
               "of the slice, the values it stands for");
  tool.set_field_names({{"tolerance", "--tolerance"}, {"fix", "--fix"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
