// alta-eval: evaluate a model at the positions of a stream.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/evaluate.h"
#include "alta/filter/grid.h"
#include "alta/model/model_file.h"

namespace {

struct Options {
  std::string model_path;
  std::string grid, resolution, min, max;
  bool cells = false;
};

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-eval", "Evaluate a model at the positions of a stream");
  Options options;
  tool.app()
      .add_option("model", options.model_path, "Model file (alta-fit's output, or JSON)")
      ->required()
      ->type_name("FILE");
  tool.app()
      .add_option("--grid", options.grid,
                  "Evaluate on a grid instead of a stream: 'merl' (MERL's bins above the "
                  "horizon, for alta-write-merl) or a parametrization name")
      ->type_name("NAME");
  tool.app()
      .add_option("--resolution", options.resolution, "Grid points per coordinate, e.g. 90,90")
      ->type_name("N,...");
  tool.app().add_option("--min", options.min, "Grid's first point")->type_name("X,...");
  tool.app().add_option("--max", options.max, "Grid's last point")->type_name("X,...");
  tool.app().add_flag("--cells", options.cells,
                      "--min and --max are the edges of the grid's cells, each point the centre "
                      "of its cell (the default of 2-D grids without --min and --max: an "
                      "image's pixels)");
  // GridSpec's fields, as its messages name them.
  tool.set_field_names(
      {{"grid", "--grid"}, {"resolution", "--resolution"}, {"min", "--min"}, {"max", "--max"}});
  return tool.run(argc, argv, [&] {
    const auto model = alta::model::read_model(options.model_path);
    alta::filter::ModelEvaluator eval(model, tool.output());
    if (options.grid.empty()) {
      if (!options.resolution.empty() || !options.min.empty() || !options.max.empty() ||
          options.cells)
        throw alta::UsageError("--resolution, --min, --max and --cells describe a --grid");
      if (alta::stream::copy_datasets(tool.input_stream(), eval) == 0)
        throw alta::DataError(tool.input_stream().name() + " holds no dataset");
      return;
    }
    if (tool.input_path() != "-")
      throw alta::UsageError("--grid evaluates on a grid: give no input stream");
    alta::filter::GridRequest request{options.grid, {}, {}, {}, options.cells};
    // An option not given is an empty list, for grid_spec to judge.
    const auto list = [](const char* flag, const std::string& text) {
      return text.empty() ? std::vector<double>{} : alta::cli::parse_number_list(flag, text);
    };
    for (double r : list("--resolution", options.resolution))
      request.resolution.push_back(static_cast<int>(r));
    request.min = list("--min", options.min);
    request.max = list("--max", options.max);
    const auto grid = alta::filter::grid_spec(request);
    alta::stream::Header base;
    base.dim_out = model.channels();
    base.history = model.origin().history;
    base.metadata = model.origin().metadata;
    alta::filter::write_grid(grid, base, eval);
  });
}
