// alta-write-exr: a 2-D dataset of an alta stream as an OpenEXR image.
#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/exr.h"
#include "alta/io/number_format.h"

namespace {

struct Options {
  bool float_pixels = false;
  std::string compression = "zip";
  std::string fill, param;
  bool drop_bounds = false;
};

void run(alta::cli::Tool& tool, const Options& o) {
  alta::io::ExrWriteOptions options;
  options.float_pixels = o.float_pixels;
  options.compression = o.compression;
  if (!o.fill.empty()) options.fill = alta::cli::parse_number_list("--fill", o.fill, 1)[0];
  if (!o.param.empty()) {
    options.parametrization = alta::param::parse_parametrization(o.param);
    if (!options.parametrization)
      throw alta::UsageError("unknown parametrization " + alta::in_quotes(o.param) +
                             " for --param; see alta-reparam --list");
  }
  options.drop_bounds = o.drop_bounds;
  alta::io::ExrWriter writer(tool.output_fd(), "stdout", options);
  auto sink = tool.with_history(writer);
  if (alta::stream::copy_datasets(tool.input_stream(), *sink) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  // Only now is the stream known whole, up to its closing frame.
  writer.write();
  const auto& s = writer.summary();
  const auto& l = s.layout;
  using alta::io::format_double;
  tool.verbose("wrote " + std::to_string(l.width) + " x " + std::to_string(l.height) +
               " pixels of " + std::to_string(s.samples) + " samples (" + s.grid + ": x0 from " +
               format_double(l.min[0]) + " to " + format_double(l.max[0]) + ", x1 from " +
               format_double(l.min[1]) + " to " + format_double(l.max[1]) + "), " +
               std::to_string(s.filled) + " pixels filled");
  if (s.moved)
    tool.warn(std::to_string(s.moved) +
              " samples were within a millionth of a pixel of their column's or row's "
              "position but not on it; the image records one position per column and row");
  if (s.bounds_dropped) tool.warn("the data's confidence intervals were dropped");
  if (alta::io::exr_compression_is_lossy(o.compression, o.float_pixels))
    tool.warn("the compression " + o.compression +
              " is lossy: the pixels do not read back exactly");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-write-exr",
                       "Write a 2-D dataset of an alta stream as an OpenEXR image",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kBinary);
  Options options;
  auto& app = tool.app();
  app.add_flag("--float", options.float_pixels,
               "Write 32-bit float pixels (exact for alta) instead of 16-bit half ones");
  app.add_option("--compression", options.compression,
                 "OpenEXR compression: none, rle, zips, zip (default), piz, pxr24, b44, b44a, "
                 "dwaa, dwab")
      ->type_name("NAME");
  app.add_option("--fill", options.fill,
                 "Value of the pixels no sample reaches (an error otherwise)")
      ->type_name("VALUE");
  app.add_option("--param", options.param,
                 "Parametrization of UNKNOWN_INPUT data (one of 2 coordinates)")
      ->type_name("NAME");
  app.add_flag("--drop-bounds", options.drop_bounds,
               "Write data with confidence intervals without them (refused otherwise)");
  tool.set_field_names({{"float_pixels", "--float"},
                        {"compression", "--compression"},
                        {"fill", "--fill"},
                        {"parametrization", "--param"},
                        {"drop_bounds", "--drop-bounds"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
