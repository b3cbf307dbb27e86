// alta-read-text: ALTA text or binary data as an alta stream.
#include "alta/cli/tool.h"
#include "alta/io/alta_data_reader.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-read-text", "Read ALTA text or binary data as an alta stream",
                       alta::cli::InputKind::kFile);
  return tool.run(argc, argv, [&] {
    alta::io::read_alta_data(tool.input_path(), tool.output());
    tool.verbose("read " + std::to_string(tool.output_stream().samples_written()) + " samples");
  });
}
