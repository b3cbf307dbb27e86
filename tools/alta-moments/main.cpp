// alta-moments: the moments and cumulants of a dataset over its
// coordinates, per channel.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/fd_writer.h"
#include "alta/stats/moments.h"
#include "alta/stream/reader.h"

namespace {

struct Options {
  std::vector<std::string> dims;
  int order = 4, resolution = 32, neighbours = 8;
  bool alta = false, json = false;
};

// --dims by index or by coordinate name.
std::vector<int> dims_of(const std::vector<std::string>& names, const alta::stream::Header& h) {
  std::vector<int> dims;
  for (const auto& n : names) {
    if (!n.empty() && n.find_first_not_of("0123456789") == std::string::npos) {
      dims.push_back(std::stoi(n.substr(0, 9)));
      continue;
    }
    const auto k = alta::param::find_coordinate(h.parametrization, n);
    if (!k)
      throw alta::UsageError(std::string(alta::param::name(h.parametrization)) +
                             " has no coordinate " + alta::in_quotes(n) + " (--dims)");
    dims.push_back(*k);
  }
  return dims;
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::stream::SampleCollector c;
  if (alta::stream::copy_datasets(tool.input_stream(), c) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  alta::io::FdWriter out(tool.output_fd());
  std::size_t k = 0;
  for (const auto& d : c.datasets()) {
    alta::stats::MomentOptions m;
    m.dims = dims_of(o.dims, d.header);
    m.max_order = o.order;
    m.resolution = o.resolution;
    m.interpolation.neighbours = o.neighbours;
    m.alta = o.alta;
    const auto moments = alta::stats::moments(d.header, d.samples, m);
    if (c.datasets().size() > 1 && !o.json) out.write("# dataset " + std::to_string(++k) + "\n");
    out.write(o.json ? alta::stats::moments_json(moments) : alta::stats::format_moments(moments));
    tool.verbose("dataset of " + std::to_string(d.samples.size()) + " samples: " + moments.rule);
  }
  out.flush();
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-moments",
                       "Moments and cumulants of a dataset over its coordinates, per channel",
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
  app.add_flag("--json", o.json, "Print each dataset's figures as one JSON object");
  tool.set_field_names({{"dims", "--dims"},
                        {"max_order", "--order"},
                        {"resolution", "--resolution"},
                        {"neighbours", "--neighbours"}});
  return tool.run(argc, argv, [&] { run(tool, o); });
}
