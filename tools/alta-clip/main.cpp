// alta-clip: keep the samples inside a box of input coordinates and values.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/clip.h"

namespace {

struct Options {
  std::string min, max, ymin, ymax;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--min", o.min,
                 "Lower bounds of the inputs, comma-separated, in the data's "
                 "own coordinates")
      ->type_name("X,...");
  app.add_option("--max", o.max, "Upper bounds of the inputs")->type_name("X,...");
  app.add_option("--ymin", o.ymin, "Lower bounds of the values, one per channel")
      ->type_name("Y,...");
  app.add_option("--ymax", o.ymax, "Upper bounds of the values, one per channel")
      ->type_name("Y,...");
}

void run(alta::cli::Tool& tool, const Options& o) {
  using alta::cli::parse_number_list;
  alta::filter::ClipOptions box;
  if (!o.min.empty()) box.min = parse_number_list("--min", o.min);
  if (!o.max.empty()) box.max = parse_number_list("--max", o.max);
  if (!o.ymin.empty()) box.ymin = parse_number_list("--ymin", o.ymin);
  if (!o.ymax.empty()) box.ymax = parse_number_list("--ymax", o.ymax);
  alta::filter::ClipFilter clip(box, tool.output());
  if (alta::stream::copy_datasets(tool.input_stream(), clip) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  tool.verbose("kept " + std::to_string(clip.kept()) + " samples, dropped " +
               std::to_string(clip.dropped()));
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-clip", "Keep the samples inside a box of inputs and values");
  Options options;
  add_options(tool.app(), options);
  // ClipOptions' fields, as its messages name them.
  tool.set_field_names(
      {{"min", "--min"}, {"max", "--max"}, {"ymin", "--ymin"}, {"ymax", "--ymax"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
