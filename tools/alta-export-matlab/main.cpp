// alta-export-matlab: a model as a GNU Octave / MATLAB function file.
#include "alta/cli/tool.h"
#include "alta/export/matlab.h"
#include "alta/io/fd_writer.h"
#include "alta/model/model_file.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-export-matlab",
                       "Write a model as a GNU Octave / MATLAB function rho = NAME(V, L), "
                       "vectorized over the rows of V and L",
                       alta::cli::InputKind::kNone, alta::cli::OutputKind::kText);
  std::string model_path;
  alta::exporter::MatlabOptions options;
  tool.app()
      .add_option("model", model_path, "Model file (alta-fit's output, or JSON); - for stdin")
      ->required()
      ->type_name("FILE");
  tool.app()
      .add_option("--name", options.name,
                  "The function's name (default alta_brdf); write it to NAME.m, where Octave "
                  "and MATLAB look for it")
      ->type_name("NAME");
  tool.set_field_names({{"name", "--name"}});
  return tool.run(argc, argv, [&] {
    // A bad name is a bad command line, whatever the model.
    options.validate();
    const auto model = alta::model::read_model(model_path);
    alta::io::FdWriter out(tool.output_fd());
    out.write(alta::exporter::export_matlab(model, options));
    out.flush();
  });
}
