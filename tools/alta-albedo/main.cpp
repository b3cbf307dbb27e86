// alta-albedo: the directional albedo of a model or of measured data, and
// whether it conserves energy.
#include <cmath>
#include <numbers>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/interpolate.h"
#include "alta/io/fd_writer.h"
#include "alta/model/model_file.h"
#include "alta/stats/albedo.h"
#include "alta/stream/reader.h"

namespace {

using alta::param::Parametrization;

struct Options {
  std::string file, theta = "0:5:85", method = "idw";
  int points = 64;
  bool data = false;
};

// "0:5:85" (first:step:last) or "0,30,60", in degrees.
std::vector<double> angles(const std::string& text) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::string commas = text;
    for (char& c : commas)
      if (c == ':') c = ',';
    const auto parts = alta::cli::parse_number_list("--theta", commas);
    if (parts.size() != 3 || !(parts[1] > 0))
      throw alta::UsageError("--theta takes FIRST:STEP:LAST or a list, not " +
                             alta::in_quotes(text));
    for (double t = parts[0]; t <= parts[2] + 1e-9; t += parts[1]) out.push_back(t);
  } else {
    out = alta::cli::parse_number_list("--theta", text);
  }
  for (double& t : out) t *= std::numbers::pi / 180;
  return out;
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::stats::AlbedoOptions options;
  options.theta_i = angles(o.theta);
  options.points = o.points;
  options.validate();
  alta::stats::Albedo a;
  if (o.data) {
    alta::stream::StreamReader reader(o.file);
    alta::stream::SampleCollector c;
    if (alta::stream::copy_datasets(reader, c) != 1)
      throw alta::DataError(reader.name() + " must hold one dataset");
    alta::filter::InterpolationOptions io;
    io.method = *alta::filter::parse_method(o.method);
    io.outside = alta::filter::Outside::kZero;
    const auto& d = c.datasets()[0];
    const alta::filter::Interpolant f(d.header, d.samples, io);
    std::vector<char> kept;
    a = alta::stats::albedo(
        [&](const double* x, std::size_t n, double* out) {
          f.evaluate(Parametrization::kSphericalTlPlTvPv, 4, x, n, out, kept);
        },
        f.channels(), options);
  } else {
    a = alta::stats::albedo(alta::model::read_model(o.file), options);
  }
  alta::io::FdWriter out(tool.output_fd());
  out.write(alta::stats::format_albedo(a));
  out.flush();
  for (const auto& w : alta::stats::energy_warnings(a)) tool.warn(w);
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-albedo",
                       "Directional albedo of a model or of measured data: does it conserve "
                       "energy?",
                       alta::cli::InputKind::kNone, alta::cli::OutputKind::kText);
  Options o;
  auto& app = tool.app();
  app.add_option("file", o.file, "Model file (or, with --data, a stream of measured data)")
      ->required()
      ->type_name("FILE");
  app.add_flag("--data", o.data,
               "FILE is measured data, interpolated at the quadrature's directions");
  app.add_option("--method", o.method, "With --data: idw, linear or nearest (alta-interpolate)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"idw", "linear", "nearest"}));
  app.add_option("--theta", o.theta,
                 "Incidence angles in degrees: FIRST:STEP:LAST or a list (default 0:5:85)")
      ->type_name("LIST");
  app.add_option("--points", o.points,
                 "Points per coordinate of the coarser rule over the hemisphere (default 64; "
                 "the finer has twice)")
      ->type_name("N");
  tool.set_field_names({{"theta_i", "--theta"}, {"points", "--points"}});
  return tool.run(argc, argv, [&] { run(tool, o); });
}
