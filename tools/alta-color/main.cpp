// alta-color: turn spectral values into CIE XYZ, linear sRGB or luminance,
// and RGB and XYZ into each other.
#include <algorithm>
#include <cstdio>

#include "alta/cli/tool.h"
#include "alta/error.h"
#include "alta/filter/color.h"
#include "alta/io/number_format.h"

namespace {

// A share of the white's X, Y or Z outside the data's range above which
// the colour is called truncated (400..700 nm under D65 loses 0.2%, 0.04%
// and 0.33%), and a step (nm) beyond which the spectrum between two
// samples is a guess: CIE 15 and ASTM E308 tabulate weights for steps of
// 10 and 20 nm at most.
constexpr double kMissingWarning = 0.01, kWidestStep = 20;

struct Options {
  std::string to, illuminant = "D65";
};

// "0.2%" with two significant decimals at most.
std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g%%", 100 * share);
  return buf;
}

std::string nm(double w) { return alta::io::format_double(w); }

// Says what each dataset's conversion did (-v), and warns where the
// colour rests on a guess: a range that misses much of the observer, or
// samples too far apart for a straight line between them to be the
// spectrum.
void report(const alta::cli::Tool& tool, const alta::filter::ColorConversion& c,
            bool illuminant_given) {
  using alta::param::OutputKind;
  const std::string from(alta::param::name(c.from)), to(alta::param::name(c.to));
  if (c.from != OutputKind::kSpectral) {
    tool.verbose(c.unchanged ? from + " values passed unchanged" : from + " converted to " + to);
    if (illuminant_given)
      tool.warn("--illuminant applies to spectral values only; these are " + from);
    return;
  }
  const std::string range = nm(c.first) + ".." + nm(c.last) + " nm";
  const std::string missing =
      percent(c.missing[0]) + ", " + percent(c.missing[1]) + ", " + percent(c.missing[2]);
  tool.verbose("spectral values (" + std::to_string(c.wavelengths) + " wavelengths, " + range +
               ", steps up to " + nm(c.widest_step) + " nm) converted to " + to + "; outside " +
               range + " the white's X, Y, Z lose " + missing);
  if (std::max({c.missing[0], c.missing[1], c.missing[2]}) > kMissingWarning)
    tool.warn("the wavelengths cover " + range + " only: outside them the spectrum counts as " +
              "zero, which takes " + missing + " of the white's X, Y, Z away");
  if (c.widest_step > kWidestStep)
    tool.warn("wavelengths up to " + nm(c.widest_step) + " nm apart: between them the " +
              "spectrum is taken as a straight line, a rough guess for a colour");
}

void run(alta::cli::Tool& tool, const Options& o) {
  alta::filter::ColorOptions options;
  const auto to = alta::param::parse_output_kind(o.to);
  if (!to)
    throw alta::UsageError("unknown kind " + alta::in_quotes(o.to) + " for --to; " +
                           "it takes xyz, rgb or luminance");
  options.to = *to;
  const auto illuminant = alta::color::parse_illuminant(o.illuminant);
  if (!illuminant)
    throw alta::UsageError("unknown illuminant " + alta::in_quotes(o.illuminant) +
                           "; --illuminant takes D65 or E");
  options.illuminant = *illuminant;
  alta::filter::ColorConverter convert(options, tool.output());
  const bool given = tool.app().count("--illuminant") > 0;
  std::size_t reported = 0;
  alta::stream::StreamReader& in = tool.input_stream();
  while (alta::stream::copy_dataset(in, convert))
    for (; reported < convert.conversions().size(); ++reported)
      report(tool, convert.conversions()[reported], given);
  if (reported == 0) throw alta::DataError(in.name() + " holds no dataset");
}

}  // namespace

int main(int argc, char** argv) {
  alta::cli::Tool tool("alta-color", "Turn spectral values into CIE XYZ, sRGB or luminance");
  Options options;
  tool.app()
      .add_option("--to", options.to, "What the values become: xyz, rgb (linear sRGB) or luminance")
      ->type_name("KIND")
      ->required();
  tool.app()
      .add_option("--illuminant", options.illuminant,
                  "The light spectral values are seen under: D65 (default) or E")
      ->type_name("NAME");
  tool.set_field_names({{"to", "--to"}});
  return tool.run(argc, argv, [&] { run(tool, options); });
}
