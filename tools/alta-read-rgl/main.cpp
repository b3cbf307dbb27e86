// alta-read-rgl: an RGL/EPFL tensor file (.bsdf) as an alta stream: its
// measured samples, or the BSDF evaluated on a grid.
#include "alta/cli/grid_options.h"
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/grid.h"
#include "alta/io/rgl.h"

namespace {

using alta::io::RglValidMask;
using alta::io::RglValues;

struct Options {
  std::string values = "auto", valid = "auto";
  alta::cli::GridOptions grid;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--values", o.values,
                 "Which table: rgb, spectral, luminance, or auto (rgb if the file has it, else "
                 "its spectra)")
      ->check(CLI::IsMember({"auto", "rgb", "spectral", "luminance"}))
      ->type_name("KIND");
  app.add_option("--valid", o.valid,
                 "How to read the file's valid mask: auto (tell from where its bits fall), "
                 "as-is, inverted (bits set where invalid), or ignore")
      ->check(CLI::IsMember({"auto", "as-is", "inverted", "ignore"}))
      ->type_name("HOW");
  o.grid.add_to(app, "Evaluate on a grid instead");
}

RglValues values_of(const std::string& s) {
  return s == "rgb"         ? RglValues::kRgb
         : s == "spectral"  ? RglValues::kSpectral
         : s == "luminance" ? RglValues::kLuminance
                            : RglValues::kAuto;
}

void run(alta::cli::Tool& tool, const Options& o) {
  if (!o.grid.wanted()) {
    alta::io::RglReadOptions options;
    options.values = values_of(o.values);
    options.valid = o.valid == "as-is"      ? RglValidMask::kAsIs
                    : o.valid == "inverted" ? RglValidMask::kInverted
                    : o.valid == "ignore"   ? RglValidMask::kIgnore
                                            : RglValidMask::kAuto;
    const auto s = alta::io::read_rgl(tool.input_path(), tool.output(), options);
    std::string mask = "no valid mask";
    if (s.has_mask)
      mask = s.mask_reading == RglValidMask::kIgnore
                 ? "valid mask ignored"
                 : std::string("valid mask read ") +
                       (s.mask_reading == RglValidMask::kAsIs ? "as is" : "inverted") +
                       (options.valid == RglValidMask::kAuto
                            ? " (bits agreeing: " + std::to_string(s.mask_as_is_votes) +
                                  " as is, " + std::to_string(s.mask_inverted_votes) + " inverted)"
                            : "");
    tool.verbose("read '" + s.description + "': " + std::to_string(s.incident) +
                 " incident directions x " + std::to_string(s.grid_width) + " x " +
                 std::to_string(s.grid_height) + " grid points; wrote " +
                 std::to_string(s.samples) + " samples, dropped " +
                 std::to_string(s.below_horizon) + " below the horizon and " +
                 std::to_string(s.masked) + " masked; " + mask);
    return;
  }
  if (o.valid != "auto") throw alta::UsageError("--valid reads the measured samples, not a --grid");
  const auto grid = alta::filter::grid_spec(
      {o.grid.grid, o.grid.resolution_list(), o.grid.min_list(), o.grid.max_list(), o.grid.cells});
  const auto file = alta::io::TensorFile::read(tool.input_path());
  const alta::io::RglBsdf bsdf(file, values_of(o.values));
  tool.verbose("read '" + bsdf.description() +
               "': " + std::to_string(bsdf.theta_i().size() * bsdf.phi_i().size()) +
               " incident directions, " + (bsdf.isotropic() ? "isotropic" : "anisotropic"));
  alta::io::RglEvaluator eval(bsdf, tool.output());
  alta::filter::write_grid(grid, alta::io::rgl_header(bsdf, tool.input_path()), eval);
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-read-rgl",
                       "Read an RGL/EPFL tensor file (.bsdf) as an alta stream: its measured "
                       "samples, or its BSDF on a grid",
                       alta::cli::InputKind::kFile);
  Options options;
  add_options(tool.app(), options);
  tool.set_field_names({{"grid", "--grid"},
                        {"resolution", "--resolution"},
                        {"min", "--min"},
                        {"max", "--max"},
                        {"valid", "--valid"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
