// alta-write-merl: an alta stream of RGB samples as a MERL BRDF binary file.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/merl.h"

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-write-merl",
                       "Write an alta stream of RGB samples as a MERL BRDF binary file",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kBinary);
  return tool.run(argc, argv, [&] {
    alta::io::MerlWriter writer(tool.output_fd());
    if (alta::stream::copy_datasets(tool.input_stream(), writer) == 0)
      throw alta::DataError(tool.input_stream().name() + " holds no dataset");
    // Only now is the stream known whole, up to its closing frame.
    writer.write();
    const auto& s = writer.summary();
    tool.verbose("placed " + std::to_string(s.samples) + " samples in " +
                 std::to_string(s.cells_filled) + " of " + std::to_string(alta::io::kMerlCells) +
                 " cells; the others are -1");
    if (s.duplicates)
      tool.warn(std::to_string(s.duplicates) +
                " samples fell into a cell already filled; the last one was kept");
    if (s.off_grid)
      tool.warn(std::to_string(s.off_grid) +
                " samples were not on a MERL bin position and went to the nearest bin");
  });
}
