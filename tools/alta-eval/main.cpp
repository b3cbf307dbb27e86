// alta-eval: evaluate a model at the positions of a stream.
#include "alta/cli/grid_options.h"
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/evaluate.h"
#include "alta/filter/grid.h"
#include "alta/model/model_file.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-eval", "Evaluate a model at the positions of a stream");
  std::string model_path;
  alta::cli::GridOptions grid_options;
  tool.app()
      .add_option("model", model_path, "Model file (alta-fit's output, or JSON)")
      ->required()
      ->type_name("FILE");
  grid_options.add_to(tool.app(), "Evaluate on a grid instead of a stream");
  // GridSpec's fields, as its messages name them.
  tool.set_field_names(
      {{"grid", "--grid"}, {"resolution", "--resolution"}, {"min", "--min"}, {"max", "--max"}});
  return tool.run(argc, argv, [&] {
    const auto model = alta::model::read_model(model_path);
    alta::filter::ModelEvaluator eval(model, tool.output());
    if (!grid_options.wanted()) {
      if (alta::stream::copy_datasets(tool.input_stream(), eval) == 0)
        throw alta::DataError(tool.input_stream().name() + " holds no dataset");
      return;
    }
    if (tool.input_path() != "-")
      throw alta::UsageError("--grid evaluates on a grid: give no input stream");
    const auto grid = alta::filter::grid_spec({grid_options.grid, grid_options.resolution_list(),
                                               grid_options.min_list(), grid_options.max_list(),
                                               grid_options.cells});
    alta::stream::Header base;
    base.dim_out = model.channels();
    base.history = model.origin().history;
    base.metadata = model.origin().metadata;
    alta::filter::write_grid(grid, base, eval);
  });
}
