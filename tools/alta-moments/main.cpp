// alta-moments: the moments and cumulants of a dataset or a model over its
// coordinates, per channel.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/fd_writer.h"
#include "alta/model/model_file.h"
#include "alta/stats/moments.h"
#include "alta/stream/reader.h"

namespace {

struct Options {
  std::vector<std::string> dims;
  std::string model, param, min, max, measure = "coordinates";
  int order = 4, resolution = 32, neighbours = 8, points = 0;
  bool alta = false, json = false;
};

alta::stats::MomentOptions moment_options(const Options& o, alta::param::Parametrization p) {
  alta::stats::MomentOptions m;
  m.dims = alta::stats::parse_dims(o.dims, p);
  m.max_order = o.order;
  m.resolution = o.resolution;
  m.interpolation.neighbours = o.neighbours;
  m.alta = o.alta;
  m.points = o.points;
  m.measure = o.measure == "solid-angle" ? alta::stats::Measure::kSolidAngle
                                         : alta::stats::Measure::kCoordinates;
  return m;
}

void print(alta::cli::Tool& tool, alta::io::FdWriter& out, const Options& o,
           const alta::stats::Moments& m) {
  out.write(o.json ? alta::stats::moments_json(m) : alta::stats::format_moments(m));
  tool.verbose(m.rule);
}

void run_model(alta::cli::Tool& tool, const Options& o) {
  if (tool.input_path() != "-")
    throw alta::UsageError("--model integrates a model: give no input stream");
  if (o.alta || tool.app().count("--resolution") || tool.app().count("--neighbours"))
    throw alta::UsageError("--alta, --resolution and --neighbours are for data, not a --model");
  std::optional<alta::param::Parametrization> p;
  if (!o.param.empty() && !(p = alta::param::parse_parametrization(o.param)))
    throw alta::UsageError("unknown parametrization " + alta::in_quotes(o.param) +
                           " (--param; see alta-reparam --list)");
  const auto model = alta::model::read_model(o.model);
  const auto box = alta::stats::integration_box(
      model, p,
      o.min.empty() ? std::vector<double>{} : alta::cli::parse_number_list("--min", o.min),
      o.max.empty() ? std::vector<double>{} : alta::cli::parse_number_list("--max", o.max));
  alta::io::FdWriter out(tool.output_fd());
  print(tool, out, o, alta::stats::moments(model, box, moment_options(o, box.parametrization)));
  out.flush();
}

void run(alta::cli::Tool& tool, const Options& o) {
  if (!o.model.empty()) return run_model(tool, o);
  if (!o.param.empty() || !o.min.empty() || !o.max.empty() || o.points)
    throw alta::UsageError(
        "--param, --min, --max and --points describe the integration of a "
        "--model");
  alta::stream::SampleCollector c;
  if (alta::stream::copy_datasets(tool.input_stream(), c) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  alta::io::FdWriter out(tool.output_fd());
  std::size_t k = 0;
  for (const auto& d : c.datasets()) {
    const auto m =
        alta::stats::moments(d.header, d.samples, moment_options(o, d.header.parametrization));
    if (c.datasets().size() > 1 && !o.json) out.write("# dataset " + std::to_string(++k) + "\n");
    print(tool, out, o, m);
  }
  out.flush();
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-moments",
                       "Moments and cumulants of a dataset or a model over its coordinates, per "
                       "channel",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kText);
  Options o;
  auto& app = tool.app();
  app.add_option("--dims", o.dims, "Coordinates of the moments, by index or name (default: all)")
      ->type_name("D,...")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--order", o.order, "Highest order of the moments, 1 to 4 (default 4)")
      ->type_name("N");
  app.add_option("--resolution", o.resolution,
                 "Grid points per coordinate that scattered data is interpolated onto "
                 "(default 32)")
      ->type_name("N");
  app.add_option("-k,--neighbours", o.neighbours,
                 "Samples each grid value of scattered data is made of (default 8)")
      ->type_name("K");
  app.add_flag("--alta", o.alta,
               "ALTA's data2moments: 100 x 100 points of a slice's box, the smallest value "
               "subtracted");
  app.add_option("--measure", o.measure,
                 "coordinates (dx0 dx1 ...) or solid-angle (dwi dwo) (default coordinates)")
      ->type_name("NAME")
      ->check(CLI::IsMember({"coordinates", "solid-angle"}));
  app.add_option("--model", o.model,
                 "Integrate this model file over a box instead of reading a stream")
      ->type_name("FILE");
  app.add_option("--param", o.param,
                 "With --model: the parametrization of the box (default: a rational model's "
                 "own, else RUSIN_TH_TD_PD)")
      ->type_name("NAME");
  app.add_option("--min", o.min, "With --model: the box's first corner")->type_name("X,...");
  app.add_option("--max", o.max, "With --model: the box's last corner")->type_name("X,...");
  app.add_option("--points", o.points,
                 "With --model: Gauss-Legendre points per coordinate of the coarser rule, 2 to "
                 "1024 (default 64, 32 in 3 coordinates, 16 in 4; the finer has twice)")
      ->type_name("N");
  app.add_flag("--json", o.json, "Print each dataset's figures as one JSON object");
  tool.set_field_names({{"dims", "--dims"},
                        {"max_order", "--order"},
                        {"resolution", "--resolution"},
                        {"neighbours", "--neighbours"},
                        {"points", "--points"},
                        {"measure", "--measure"},
                        {"min", "--min"},
                        {"max", "--max"},
                        {"parametrization", "--param"}});
  return tool.run(argc, argv, [&] { run(tool, o); });
}
