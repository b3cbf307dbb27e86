// alta-read-astm: an ASTM E1392 text file (Cornell's BRDF database) as an
// alta stream.
#include "alta/cli/tool.h"
#include "alta/io/astm.h"

namespace {

struct Options {
  bool degrees = false;
  bool radians = false;
};

void add_options(CLI::App& app, Options& o) {
  auto* degrees = app.add_flag("--degrees", o.degrees,
                               "The file's angles are in degrees (ASTM files do not say)");
  app.add_flag("--radians", o.radians,
               "The file's angles are in radians, whatever their values (the default takes "
               "radians too, but refuses angles beyond 2 pi)")
      ->excludes(degrees);
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::io::AstmReadOptions options;
  if (o.degrees) options.angle_unit = alta::io::AngleUnit::kDegrees;
  if (o.radians) options.angle_unit = alta::io::AngleUnit::kRadians;
  const auto s = alta::io::read_astm(tool.input_path(), tool.output(), options);
  std::string values = std::to_string(s.values) + " " +
                       std::string(alta::param::name(s.output_kind)) + " value" +
                       (s.values == 1 ? "" : "s");
  if (o.degrees && s.rows)
    if (const auto doubt =
            alta::io::angle_unit_doubt(s.largest_angle, alta::io::AngleUnit::kDegrees, "the file");
        !doubt.empty())
      tool.warn(doubt);
  tool.verbose("read " + std::to_string(s.rows) + (s.rows == 1 ? " row" : " rows") +
               (s.num_points ? " (NUM_POINTS " + std::to_string(*s.num_points) + ")" : "") +
               " of " + (s.three_angles ? "3 angles (phi_i = 0)" : "4 angles") + " in " +
               (s.angle_unit == alta::io::AngleUnit::kDegrees ? "degrees" : "radians") + " and " +
               values);
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-read-astm",
                       "Read an ASTM E1392 text file (Cornell's BRDF measurements) as an alta "
                       "stream",
                       alta::cli::InputKind::kFile);
  Options options;
  add_options(tool.app(), options);
  tool.set_field_names({{"angle_unit", "--degrees"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
