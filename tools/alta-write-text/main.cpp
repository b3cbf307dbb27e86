// alta-write-text: an alta stream as ALTA text (or, with --binary, ALTA
// binary) data.
#include <memory>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/alta_data_writer.h"

namespace {

struct Options {
  bool binary = false;
};

void run(alta::cli::Tool& tool, const Options& o) {
  std::unique_ptr<alta::io::AltaBinaryWriter> binary;
  std::unique_ptr<alta::stream::SampleSink> writer;
  if (o.binary)
    binary = std::make_unique<alta::io::AltaBinaryWriter>(tool.output_fd());
  else
    writer = std::make_unique<alta::io::AltaTextWriter>(tool.output_fd());
  auto sink = tool.with_history(binary ? *binary : *writer);
  if (alta::stream::copy_datasets(tool.input_stream(), *sink) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  // Only now is the stream known whole, up to its closing frame.
  if (binary) binary->write();
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-write-text", "Write an alta stream as ALTA text or binary data",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kText);
  Options options;
  tool.app().add_flag("--binary", options.binary,
                      "Write ALTA binary data (#FORMAT binary) instead of text");
  tool.set_field_names({{"binary", "--binary"}});
  return tool.run(argc, argv, [&] {
    // Binary output is refused on a terminal like any binary format.
    if (options.binary) tool.set_output_kind(alta::cli::OutputKind::kBinary);
    run(tool, options);
  });
}
