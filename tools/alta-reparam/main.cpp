// alta-reparam: convert a stream's input coordinates to another
// parametrization.
#include <iostream>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/reparametrize.h"

namespace {

struct Options {
  std::string to;
  bool list = false;
};

void list_parametrizations() {
  for (auto p : alta::param::all_parametrizations())
    std::cout << alta::param::name(p) << '\t' << alta::param::dimension(p) << '\n';
}

void run(alta::cli::Tool& tool, const Options& o) {
  if (o.list) {
    if (tool.app().count("--output"))
      throw alta::UsageError("--list prints to standard output and takes no --output");
    return list_parametrizations();
  }
  if (o.to.empty()) throw alta::UsageError("--to NAME is required (see --list)");
  auto to = alta::param::parse_parametrization(o.to);
  if (!to)
    throw alta::UsageError("unknown parametrization " + alta::in_quotes(o.to) +
                           "; 'alta-reparam --list' lists the known ones");
  alta::filter::Reparametrizer convert(*to, tool.output());
  if (alta::stream::copy_datasets(tool.input_stream(), convert) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  tool.verbose("converted " + std::to_string(tool.output_stream().samples_written()) +
               " samples to " + std::string(alta::param::name(*to)));
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-reparam",
                       "Convert a stream's input coordinates to another parametrization");
  Options options;
  tool.app()
      .add_option("--to", options.to, "Target parametrization (ALTA name, any case)")
      ->type_name("NAME");
  tool.app().add_flag("--list", options.list,
                      "List the parametrizations and their dimensions, then exit");
  return tool.run(argc, argv, [&] { run(tool, options); });
}
