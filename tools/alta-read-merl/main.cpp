// alta-read-merl: a MERL BRDF binary file as an alta stream.
#include "alta/cli/tool.h"
#include "alta/io/merl.h"

namespace {

struct Options {
  bool keep_negative = false;
};

void add_options(CLI::App& app, Options& o) {
  app.add_flag("--keep-negative", o.keep_negative,
               "Keep MERL's negative cells (below the horizon or not measured)");
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::io::MerlReadOptions options;
  options.keep_negative = o.keep_negative;
  const auto summary = alta::io::read_merl(tool.input_path(), tool.output(), options);
  tool.verbose("read " + std::to_string(summary.cells) + " cells, kept " +
               std::to_string(summary.kept) + ", dropped " +
               std::to_string(summary.dropped_negative) + " negative (invalid) cells");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-read-merl", "Read a MERL BRDF binary file as an alta stream",
                       alta::cli::InputKind::kFile);
  Options options;
  add_options(tool.app(), options);
  return tool.run(argc, argv, [&] { run(tool, options); });
}
