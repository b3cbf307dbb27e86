// alta-export-glsl: a model as a GLSL function, or a BRDF Explorer file.
#include "alta/cli/tool.h"
#include "alta/export/glsl.h"
#include "alta/io/fd_writer.h"
#include "alta/model/model_file.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-export-glsl",
                       "Write a model as a GLSL function BRDF(L, V, N, X, Y), or a BRDF "
                       "Explorer .brdf file",
                       alta::cli::InputKind::kNone, alta::cli::OutputKind::kText);
  std::string model_path;
  alta::exporter::GlslOptions options;
  tool.app()
      .add_option("model", model_path, "Model file (alta-fit's output, or JSON); - for stdin")
      ->required()
      ->type_name("FILE");
  tool.app().add_flag("--explorer", options.explorer,
                      "Write a BRDF Explorer .brdf file whose parameters are the model's free "
                      "parameters");
  return tool.run(argc, argv, [&] {
    const auto model = alta::model::read_model(model_path);
    alta::io::FdWriter out(tool.output_fd());
    out.write(alta::exporter::export_glsl(model, options));
    out.flush();
  });
}
