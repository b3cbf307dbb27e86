// alta-dump: every frame of a stream (data or models) as JSON or text.
#include "alta/cli/tool.h"
#include "alta/io/fd_writer.h"
#include "alta/stream/dump.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-dump", "Print every frame of a stream or model file as JSON or text",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kText);
  bool text = false, close = false;
  tool.app().add_flag("--text", text,
                      "Cap'n Proto's text form instead of JSON (one frame per line)");
  tool.app().add_flag("--close", close,
                      "Print the Close frames too (each stream ends with one; checked either way)");
  return tool.run(argc, argv, [&] {
    alta::io::FdWriter out(tool.output_fd());
    alta::stream::dump_stream(
        tool.input_path(), text ? alta::stream::DumpFormat::kText : alta::stream::DumpFormat::kJson,
        close, [&](const std::string& s) { out.write(s); });
    out.flush();
  });
}
