// alta-export-cpp: a model as a self-contained C++ header.
#include "alta/cli/tool.h"
#include "alta/export/cpp.h"
#include "alta/io/fd_writer.h"
#include "alta/model/model_file.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-export-cpp",
                       "Write a model as a self-contained C++ header (brdf(V, L))",
                       alta::cli::InputKind::kNone, alta::cli::OutputKind::kText);
  std::string model_path;
  tool.app()
      .add_option("model", model_path, "Model file (alta-fit's output, or JSON); - for stdin")
      ->required()
      ->type_name("FILE");
  return tool.run(argc, argv, [&] {
    const auto model = alta::model::read_model(model_path);
    alta::io::FdWriter out(tool.output_fd());
    out.write(alta::exporter::export_cpp(model));
    out.flush();
  });
}
