// alta-write-png: a 2-D dataset of an alta stream as a PNG picture to look
// at: a tone-mapped preview of RGB values, or one channel in a colour map.
#include <cmath>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/io/number_format.h"
#include "alta/io/png.h"

namespace {

struct Options {
  std::string color_map, channel, exposure, min, max, decades, scale, background, param;
  bool log = false, transparent = false;
  std::optional<bool> color_bar;
};

double number(const std::string& option, const std::string& text) {
  return alta::cli::parse_number_list(option, text, 1)[0];
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::io::PngWriteOptions w;
  if (!o.color_map.empty()) {
    w.color_map = alta::image::parse_color_map(o.color_map);
    if (!w.color_map)
      throw alta::UsageError("unknown colour map " + alta::in_quotes(o.color_map) +
                             " for --colormap: viridis, magma or diverging");
  }
  w.channel = o.channel;
  w.log = o.log;
  if (!o.exposure.empty()) w.exposure = number("--exposure", o.exposure);
  if (!o.min.empty()) w.min = number("--min", o.min);
  if (!o.max.empty()) w.max = number("--max", o.max);
  if (!o.decades.empty()) w.decades = number("--decades", o.decades);
  if (!o.scale.empty()) {
    const double k = number("--scale", o.scale);
    if (!(k >= 1 && k <= alta::image::kMaxPictureSide && k == std::floor(k)))
      throw alta::UsageError("--scale must be a whole number from 1 to " +
                             std::to_string(alta::image::kMaxPictureSide) + ", not " + o.scale);
    w.scale = static_cast<int>(k);
  }
  if (!o.background.empty()) {
    const auto c = alta::cli::parse_number_list("--background", o.background, 3);
    for (double x : c)
      if (!(x >= 0 && x <= 255 && x == std::floor(x)))
        throw alta::UsageError("--background takes three 8-bit sRGB codes, 0 to 255, not " +
                               alta::in_quotes(o.background));
    w.background = {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                    static_cast<std::uint8_t>(c[2]), 255};
  }
  w.transparent = o.transparent;
  w.color_bar = o.color_bar;
  if (!o.param.empty()) {
    w.parametrization = alta::param::parse_parametrization(o.param);
    if (!w.parametrization)
      throw alta::UsageError("unknown parametrization " + alta::in_quotes(o.param) +
                             " for --param; see alta-reparam --list");
  }
  alta::io::PngWriter writer(tool.output_fd(), "stdout", w);
  auto sink = tool.with_history(writer);
  if (alta::stream::copy_datasets(tool.input_stream(), *sink) == 0)
    throw alta::DataError(tool.input_stream().name() + " holds no dataset");
  // Only now is the stream known whole, up to its closing frame.
  writer.write();
  const auto& s = writer.summary();
  using alta::io::format_double;
  tool.verbose("wrote a " + std::to_string(s.width) + " x " + std::to_string(s.height) +
               " picture of " + std::to_string(s.layout.width) + " x " +
               std::to_string(s.layout.height) + " pixels (" + s.grid + "), each " +
               std::to_string(s.scale_factor) + " x " + std::to_string(s.scale_factor) + ": " +
               (s.mode == "preview" ? "a preview of " : "the " + s.mode + " colour map of ") +
               s.channel + " from " + format_double(s.scale.lo) + " to " +
               format_double(s.scale.hi) + (s.scale.log ? " (log)" : "") + "; " +
               std::to_string(s.empty) + (s.empty == 1 ? " pixel" : " pixels") +
               " without a sample, " + std::to_string(s.below) +
               (s.below == 1 ? " value" : " values") + " below the range and " +
               std::to_string(s.above) + " above it clamped");
  if (s.moved)
    tool.warn(std::to_string(s.moved) +
              " samples were within a millionth of a pixel of their column's or row's "
              "position but not on it");
  if (s.not_positive)
    tool.warn(std::to_string(s.not_positive) +
              " values are not positive: the logarithmic scale shows them at its bottom");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-write-png", "Write a 2-D dataset of an alta stream as a PNG picture",
                       alta::cli::InputKind::kStream, alta::cli::OutputKind::kBinary);
  Options o;
  auto& app = tool.app();
  const auto add = [&](const char* flag, std::string& value, const char* type, const char* help) {
    app.add_option(flag, value, help)->type_name(type);
  };
  add("--colormap", o.color_map, "NAME",
      "Show one channel in a colour map: viridis, magma, diverging (default for non-RGB data: "
      "viridis)");
  add("--channel", o.channel, "C",
      "The channel of a colour map: its number from 1, R, G, B, X, Y, Z, or a wavelength "
      "(550nm); Y of RGB data is its luminance");
  app.add_flag("--log", o.log, "Logarithmic scale: --decades below the top, or --min to --max");
  add("--decades", o.decades, "N", "Decades of a --log scale below its top (default 3)");
  add("--exposure", o.exposure, "STOPS", "Multiply a preview's values by 2^STOPS (default 0)");
  add("--min", o.min, "VALUE", "Bottom of the range shown (default: see alta-write-png(1))");
  add("--max", o.max, "VALUE", "Top of the range shown");
  add("--scale", o.scale, "K", "Draw each data pixel as K x K pixels (default: 256 on a side)");
  app.add_flag_function(
      "--colorbar", [&](auto) { o.color_bar = true; },
      "Draw a colour bar with numbers (the default for colour maps)");
  app.add_flag_function(
      "--no-colorbar", [&](auto) { o.color_bar = false; }, "Draw no colour bar");
  add("--background", o.background, "R,G,B",
      "sRGB colour of pixels without a sample and of the margins (default 128,128,128)");
  app.add_flag("--transparent", o.transparent, "Make pixels without a sample transparent");
  add("--param", o.param, "NAME", "Parametrization of UNKNOWN_INPUT data (one of 2 coordinates)");
  tool.set_field_names({{"color_map", "--colormap"},
                        {"channel", "--channel"},
                        {"log", "--log"},
                        {"decades", "--decades"},
                        {"exposure", "--exposure"},
                        {"min", "--min"},
                        {"max", "--max"},
                        {"scale", "--scale"},
                        {"color_bar", "--colorbar"},
                        {"background", "--background"},
                        {"transparent", "--transparent"},
                        {"parametrization", "--param"}});
  return tool.run(argc, argv, [&] { run(tool, o); });
}
