// alta-interpolate: the values of a measured dataset at the positions of a
// stream, by inverse distance weighting of its nearest samples.
#include "alta/cli/grid_options.h"
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/grid.h"
#include "alta/filter/interpolate.h"
#include "alta/io/number_format.h"
#include "alta/stream/reader.h"

namespace {

struct Options {
  std::string source, method = "idw", distance_param, outside = "drop";
  int neighbours = 8;
  double power = 2;
  alta::cli::GridOptions grid;
};

alta::filter::InterpolationOptions interpolation_options(const Options& o) {
  alta::filter::InterpolationOptions i;
  const auto method = alta::filter::parse_method(o.method);
  if (!method)
    throw alta::UsageError("--method is idw, linear or nearest, not " + alta::in_quotes(o.method));
  i.method = *method;
  i.neighbours = o.neighbours;
  i.power = o.power;
  if (!o.distance_param.empty()) {
    i.distance_parametrization = alta::param::parse_parametrization(o.distance_param);
    if (!i.distance_parametrization)
      throw alta::UsageError("unknown --distance-param " + alta::in_quotes(o.distance_param) +
                             "; see alta-reparam --list");
  }
  const auto outside = alta::filter::parse_outside(o.outside);
  if (!outside)
    throw alta::UsageError("--outside is drop, nearest or zero, not " + alta::in_quotes(o.outside));
  i.outside = *outside;
  i.validate();
  return i;
}

// The source's first dataset, whole.
alta::stream::SampleCollector::Dataset read_source(const std::string& path) {
  alta::stream::StreamReader reader(path);
  alta::stream::SampleCollector c;
  alta::stream::copy_datasets(reader, c);
  if (c.datasets().empty()) throw alta::DataError(reader.name() + " holds no dataset");
  if (c.datasets().size() > 1)
    throw alta::DataError(reader.name() + " holds " + std::to_string(c.datasets().size()) +
                          " datasets; the source of an interpolation is one");
  return std::move(c.datasets().front());
}

void run(alta::cli::Tool& tool, const Options& o) {
  const auto options = interpolation_options(o);
  if (o.source == "-" && tool.input_path() == "-" && o.grid.grid.empty())
    throw alta::UsageError("both the source and the positions are standard input; name a file");
  const auto source = read_source(o.source);
  const alta::filter::Interpolant interpolant(source.header, source.samples, options);
  alta::filter::InterpolatingFilter filter(interpolant, tool.output());
  if (o.grid.wanted()) {
    if (tool.input_path() != "-")
      throw alta::UsageError("--grid interpolates on a grid: give no stream of positions");
    alta::stream::Header base;
    base.dim_out = interpolant.channels();
    base.metadata = source.header.metadata;
    alta::filter::write_grid(
        alta::filter::grid_spec({o.grid.grid, o.grid.resolution_list(), o.grid.min_list(),
                                 o.grid.max_list(), o.grid.cells}),
        base, filter);
  } else if (alta::stream::copy_datasets(tool.input_stream(), filter) == 0) {
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  }
  const std::string how =
      o.method != "idw"
          ? o.method + " on the source's grid"
          : std::to_string(std::min<std::size_t>(options.neighbours, source.samples.size())) +
                " neighbours, power " + alta::io::format_double(options.power);
  tool.verbose("interpolated " + std::to_string(filter.kept()) + " positions from " +
               std::to_string(source.samples.size()) + " samples (" + how + "); " +
               std::to_string(filter.dropped()) + " outside the source's reach dropped");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-interpolate",
                       "The values of a measured dataset at the positions of a stream");
  Options o;
  auto& app = tool.app();
  app.add_option("source", o.source, "The measured dataset (an alta stream of one dataset)")
      ->required()
      ->type_name("FILE");
  app.add_option("--method", o.method,
                 "idw: the nearest samples weighted by inverse distance (default); linear: "
                 "multilinear between the nodes of a grid (MERL's included); nearest: the "
                 "nearest node")
      ->type_name("idw|linear|nearest");
  app.add_option("-k,--neighbours", o.neighbours, "Samples each value is made of (default 8)")
      ->type_name("K");
  app.add_option("--power", o.power, "Power of the inverse distance weights (default 2)")
      ->type_name("P");
  app.add_option("--distance-param", o.distance_param,
                 "Parametrization whose coordinates distances are measured in (default: the "
                 "source's; CARTESIAN: between the directions)")
      ->type_name("NAME");
  app.add_option("--outside", o.outside,
                 "Positions below the horizon or outside the box of the source's samples: "
                 "drop (default), nearest (the nearest sample's value) or zero")
      ->type_name("drop|nearest|zero");
  o.grid.add_to(app, "Interpolate on a grid instead of a stream's positions");
  tool.set_field_names({{"neighbours", "--neighbours"},
                        {"grid", "--grid"},
                        {"resolution", "--resolution"},
                        {"min", "--min"},
                        {"max", "--max"},
                        {"method", "--method"},
                        {"power", "--power"},
                        {"distance_parametrization", "--distance-param"}});
  return tool.run(argc, argv, [&] { run(tool, o); });
}
