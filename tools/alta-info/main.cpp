// alta-info: what a stream holds: parametrization, dimensions, sample
// count, ranges of inputs and values, metadata and history.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/fd_writer.h"
#include "alta/stats/dataset_summary.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-info", "Describe the datasets of an alta stream",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kText);
  return tool.run(argc, argv, [&] {
    alta::stats::Summarizer summarizer;
    if (alta::stream::copy_datasets(tool.input_stream(), summarizer) == 0)
      throw alta::DataError(tool.input_stream().name() + " holds no dataset");
    alta::io::FdWriter out(tool.output_fd());
    const auto& all = summarizer.summaries();
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (all.size() > 1)
        out.write((i ? "\n" : "") + std::string("dataset ") + std::to_string(i + 1) + ":\n");
      out.write(alta::stats::format_summary(all[i]));
    }
    out.flush();
  });
}
