#include "alta/io/astm.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "alta/param/parametrization.h"
#include "io/input_file.h"
#include "stream/sniff.h"
#include "util/text.h"

namespace alta::io {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

constexpr std::array<std::string_view, 4> kAngleNames = {"theta_i", "phi_i", "theta_s", "phi_s"};
constexpr int kPhiI = 1;
constexpr std::string_view kRgbLetters = "RGB", kXyzLetters = "XYZ";

// The kinds of value columns; a file holds one.
enum class Family { kNone, kRgb, kXyz, kSpectral, kBrdf };

std::string family_name(Family f) {
  switch (f) {
    case Family::kRgb:
      return "R, G, B";
    case Family::kXyz:
      return "X, Y, Z";
    case Family::kSpectral:
      return "wavelength";
    case Family::kBrdf:
      return "BRDF";
    case Family::kNone:
      break;
  }
  return "no";
}

// What a column of VARS holds: one of the four angles, or a value.
struct Column {
  std::string name;  // as VARS writes it
  int angle = -1;    // index into kAngleNames
  int value = -1;    // index among the values
};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// "1 row", "2 rows".
std::string rows_of(std::uint64_t n) { return std::to_string(n) + (n == 1 ? " row" : " rows"); }

std::string line_ref(const InputFile& in) {
  return in.name() + " line " + std::to_string(in.line_number());
}

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// The names of VARS: comma separated (each trimmed, so that a name may
// hold a blank, "400 nm"), or, on a line without commas, blank separated.
// Empty names after the last are a trailing separator, not columns.
std::vector<std::string_view> split_names(std::string_view rest) {
  std::vector<std::string_view> names;
  if (rest.find(',') != std::string_view::npos) {
    for (std::size_t at = 0;;) {
      const std::size_t comma = rest.find(',', at);
      names.push_back(trim_blanks(rest.substr(at, comma - at)));
      if (comma == std::string_view::npos) break;
      at = comma + 1;
    }
    while (!names.empty() && names.back().empty()) names.pop_back();
  } else {
    for (std::size_t at = 0; at < rest.size();) {
      while (at < rest.size() && blank(rest[at])) ++at;
      std::size_t end = at;
      while (end < rest.size() && !blank(rest[end])) ++end;
      if (end > at) names.push_back(rest.substr(at, end - at));
      at = end;
    }
  }
  return names;
}

// The wavelength of a name "<number>nm" (any case, blanks allowed before
// "nm"), or nothing when the name is not of that form.
std::optional<double> wavelength_of(std::string_view name) {
  if (name.size() < 3 || !util::iequals(name.substr(name.size() - 2), "nm")) return std::nullopt;
  const std::string_view number = trim_blanks(name.substr(0, name.size() - 2));
  double w = 0;
  const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), w);
  if (number.empty() || ec != std::errc() || ptr != number.data() + number.size())
    return std::nullopt;
  return w;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + in_quotes(n);
  return out;
}

// The columns of a VARS line, and what the samples' header says of them.
struct Layout {
  std::vector<Column> columns;
  Family family = Family::kNone;
  int values = 0;
  std::vector<double> wavelengths;
  bool three_angles = false;
};

Layout parse_vars(std::string_view rest, const InputFile& in) {
  const auto bad = [&](const std::string& what) {
    return DataError(line_ref(in) + ": VARS " + what);
  };
  const std::vector<std::string_view> names = split_names(rest);
  if (names.empty())
    throw bad("names no columns; it lists them, as in 'VARS theta_i,phi_i,theta_s,phi_s,R,G,B'");
  Layout l;
  std::array<int, 4> angle_column{-1, -1, -1, -1};
  std::array<int, 3> letter_column{-1, -1, -1};  // R, G, B or X, Y, Z
  std::vector<std::string> unknown;
  const auto column = [&](std::size_t k) {
    return "column " + std::to_string(k + 1) + " " + in_quotes(std::string(names[k]));
  };
  const auto join = [&](Family f, std::size_t k) {
    if (l.family != Family::kNone && l.family != f)
      throw bad("mixes " + family_name(l.family) + " columns with " + family_name(f) + " ones (" +
                column(k) + "); a file holds values of one kind");
    l.family = f;
  };
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string_view n = names[k];
    const int col = static_cast<int>(k);
    Column c{std::string(n)};
    if (n.empty()) throw bad("column " + std::to_string(k + 1) + " has no name");
    const auto angle = std::find_if(kAngleNames.begin(), kAngleNames.end(),
                                    [&](std::string_view a) { return util::iequals(a, n); });
    const char letter =
        n.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(n[0]))) : '\0';
    if (angle != kAngleNames.end()) {
      const int a = static_cast<int>(angle - kAngleNames.begin());
      if (angle_column[a] >= 0)
        throw bad("names " + std::string(*angle) + " twice (columns " +
                  std::to_string(angle_column[a] + 1) + " and " + std::to_string(k + 1) + ")");
      angle_column[a] = col;
      c.angle = a;
    } else if (letter && (kRgbLetters.find(letter) != kRgbLetters.npos ||
                          kXyzLetters.find(letter) != kXyzLetters.npos)) {
      const bool is_rgb = kRgbLetters.find(letter) != kRgbLetters.npos;
      join(is_rgb ? Family::kRgb : Family::kXyz, k);
      const int index =
          static_cast<int>(is_rgb ? kRgbLetters.find(letter) : kXyzLetters.find(letter));
      if (letter_column[index] >= 0)
        throw bad("names " + std::string(1, letter) + " twice (columns " +
                  std::to_string(letter_column[index] + 1) + " and " + std::to_string(k + 1) + ")");
      letter_column[index] = col;
      c.value = index;
    } else if (util::iequals(n, "BRDF")) {
      join(Family::kBrdf, k);
      if (l.values > 0) throw bad("names BRDF twice (" + column(k) + ")");
      c.value = 0;
      l.values = 1;
    } else if (const auto w = wavelength_of(n)) {
      join(Family::kSpectral, k);
      if (!(*w > 0) || !std::isfinite(*w))
        throw bad(column(k) + ": a wavelength is a positive, finite number of nanometres");
      if (!l.wavelengths.empty() && !(*w > l.wavelengths.back()))
        throw bad(column(k) + " does not follow " + format_double(l.wavelengths.back()) +
                  " nm: the wavelengths of a file must increase from column to column");
      if (l.values == stream::kMaxDimOut)
        throw bad("names more than " + std::to_string(stream::kMaxDimOut) +
                  " wavelengths, more values than alta takes");
      c.value = l.values++;
      l.wavelengths.push_back(*w);
    } else {
      unknown.emplace_back(n);
    }
    l.columns.push_back(std::move(c));
  }
  if (!unknown.empty())
    throw bad("names " + std::string(unknown.size() > 1 ? "columns " : "a column ") +
              quoted_list(unknown) +
              " that alta does not know; it reads theta_i, phi_i, theta_s, phi_s (without "
              "phi_i, the light is at azimuth 0), then R, G, B, or X, Y, "
              "Z, or a column per wavelength (400nm, 412.5nm, ...), or one BRDF column");
  for (int a = 0; a < 4; ++a)
    if (a != kPhiI && angle_column[a] < 0)
      throw bad("names no " + std::string(kAngleNames[a]) +
                " column; rows give the directions of the light and the view as theta_i, "
                "phi_i, theta_s and phi_s (or theta_i, theta_s and phi_s)");
  l.three_angles = angle_column[kPhiI] < 0;
  if (l.family == Family::kRgb || l.family == Family::kXyz) {
    const std::string_view letters = l.family == Family::kRgb ? kRgbLetters : kXyzLetters;
    std::string missing;
    for (int k = 0; k < 3; ++k)
      if (letter_column[k] < 0) missing += std::string(missing.empty() ? "" : " and ") + letters[k];
    if (!missing.empty())
      throw bad("names some of " + family_name(l.family) + " but not " + missing +
                "; a file of colours has the three");
    l.values = 3;
  }
  if (l.family == Family::kNone)
    throw bad(
        "names no value columns: R, G, B, or X, Y, Z, or a column per wavelength (400nm, ...), "
        "or one BRDF column");
  return l;
}

// Header lines up to VARS: metadata, NUM_POINTS, and the columns.
struct ParsedHeader {
  std::vector<stream::MetadataEntry> entries;
  std::optional<std::string> sample_name;
  std::optional<std::uint64_t> num_points;
  std::size_t num_points_line = 0;
  std::optional<Layout> layout;
};

bool looks_numeric(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
}

void parse_header(InputFile& in, ParsedHeader& p) {
  std::string_view line;
  std::size_t bytes = 0;
  while (in.next_line(line)) {
    bytes += line.size() + 1;
    if (bytes > kMaxAstmHeaderBytes)
      throw DataError(in.name() + " has more than " + std::to_string(kMaxAstmHeaderBytes) +
                      " bytes of header lines and no VARS line: is it an ASTM E1392 file?");
    const std::string_view t = trim_blanks(line);
    if (t.empty()) continue;
    std::size_t sp = 0;
    while (sp < t.size() && !blank(t[sp])) ++sp;
    const std::string_view key = t.substr(0, sp), value = trim_blanks(t.substr(sp));
    if (looks_numeric(key.front()))
      throw DataError(line_ref(in) +
                      " looks like a row of numbers, but no VARS line before it names the "
                      "columns ('VARS theta_i,phi_i,theta_s,phi_s,...')");
    if (util::iequals(key, "VARS")) {
      p.layout = parse_vars(value, in);
      return;
    }
    if (util::iequals(key, "NUM_POINTS")) {
      if (p.num_points)
        throw DataError(line_ref(in) + ": a second NUM_POINTS line (the first is line " +
                        std::to_string(p.num_points_line) + ")");
      std::uint64_t n = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec == std::errc::result_out_of_range)
        throw DataError(line_ref(in) + ": NUM_POINTS " + std::string(value) + " is out of range");
      if (value.empty() || ec != std::errc() || ptr != value.data() + value.size())
        throw DataError(line_ref(in) + ": NUM_POINTS needs a count of rows, not " +
                        in_quotes(std::string(value)));
      p.num_points = n;
      p.num_points_line = in.line_number();
      // Checked against the rows, and not kept: the stream counts its
      // samples, and a count kept in the metadata would go stale at the
      // first alta-clip.
      continue;
    }
    if (util::iequals(key, "SAMPLE_NAME") && !p.sample_name && !value.empty())
      p.sample_name = std::string(value);
    p.entries.push_back({std::string(key), std::string(value)});
  }
  throw DataError(in.name() +
                  " has no VARS line: an ASTM E1392 file names its columns "
                  "('VARS theta_i,phi_i,theta_s,phi_s,...') before its rows");
}

// Reads the rows after VARS into sink, in blocks; counts them, and keeps the
// largest angle as written, in summary.
void read_rows(InputFile& in, const ParsedHeader& p, AngleUnit unit, bool checked_unit,
               stream::SampleSink& sink, AstmReadSummary& summary) {
  const Layout& l = *p.layout;
  const std::size_t columns = l.columns.size();
  const std::string names = [&] {
    std::string s;
    for (const auto& c : l.columns) s += (s.empty() ? "" : ",") + c.name;
    return s;
  }();
  stream::SampleBlock block(4, l.values, false);
  // Blocks of at most 8 MiB, as the ALTA text reader makes them.
  const std::size_t row_bytes = sizeof(double) * static_cast<std::size_t>(4 + l.values);
  const std::size_t block_rows =
      std::clamp<std::size_t>((std::size_t{8} << 20) / row_bytes, 1, stream::kChunkSamples);
  block.reserve(block_rows);
  std::array<double, 4> pos{};
  std::vector<double> val(static_cast<std::size_t>(l.values));
  std::uint64_t rows = 0;
  double largest_angle = 0;
  const auto field_ref = [&](std::size_t k) {
    return "field " + std::to_string(k + 1) + " (" + l.columns[k].name + ")";
  };
  std::string_view line;
  while (in.next_line(line)) {
    const char* q = line.data();
    const char* e = q + line.size();
    while (q < e && blank(*q)) ++q;
    if (q == e) continue;
    std::size_t n = 0;      // fields so far
    std::size_t empty = 0;  // the first empty field, from 1; 0: none yet
    while (q < e) {
      const char* tok = q;
      while (q < e && *q != ',' && !blank(*q)) ++q;
      const char* tok_end = q;
      while (q < e && blank(*q)) ++q;
      if (q < e && *q == ',') {
        ++q;
        while (q < e && blank(*q)) ++q;
      }
      ++n;
      if (tok == tok_end) {
        if (!empty) empty = n;
        continue;
      }
      if (empty && empty <= columns)
        throw DataError(line_ref(in) + ": " + field_ref(empty - 1) +
                        " is empty; fields are separated by one comma");
      if (n > columns)
        throw DataError(line_ref(in) + " has more than " + std::to_string(columns) +
                        " fields; VARS names " + std::to_string(columns) + " columns (" + names +
                        ")");
      const std::string_view text(tok, static_cast<std::size_t>(tok_end - tok));
      double v = 0;
      if (const auto f = util::read_number_field(text, v); f != util::NumberField::kNumber)
        throw DataError(line_ref(in) + ": " + field_ref(n - 1) + " " +
                        in_quotes(std::string(text)) + " " + std::string(util::problem_of(f)));
      const Column& c = l.columns[n - 1];
      if (c.angle >= 0) {
        if (checked_unit && std::abs(v) > kRadiansLimit)
          throw DataError(line_ref(in) + ": " + field_ref(n - 1) + " is " + std::string(text) +
                          ", beyond 2 pi: the angles look like degrees (" + field("angle_unit") +
                          ")");
        largest_angle = std::max(largest_angle, std::abs(v));
        pos[static_cast<std::size_t>(c.angle)] = unit == AngleUnit::kDegrees ? v * kDegree : v;
      } else {
        val[static_cast<std::size_t>(c.value)] = v;
      }
    }
    const std::size_t got = empty ? empty - 1 : n;
    if (got < columns)
      throw DataError(line_ref(in) + " has " + std::to_string(got) + " field" +
                      (got == 1 ? "" : "s") + "; VARS names " + std::to_string(columns) +
                      " columns (" + names + ")");
    if (p.num_points && rows == *p.num_points)
      throw DataError(line_ref(in) + " is row " + std::to_string(rows + 1) + ", but NUM_POINTS " +
                      "(line " + std::to_string(p.num_points_line) + ") says " +
                      rows_of(*p.num_points));
    if (l.three_angles) pos[kPhiI] = 0;
    block.push_back(pos.data(), val.data());
    ++rows;
    if (block.size() == block_rows) {
      sink.append(block.view());
      block.clear();
    }
  }
  if (p.num_points && rows != *p.num_points)
    throw DataError("truncated ASTM file? " + in.name() + " holds " + rows_of(rows) +
                    ", but NUM_POINTS (line " + std::to_string(p.num_points_line) + ") says " +
                    std::to_string(*p.num_points));
  if (block.size()) sink.append(block.view());
  summary.rows = rows;
  summary.largest_angle = largest_angle;
}

}  // namespace

AstmReadSummary read_astm(const std::string& path, stream::SampleSink& sink,
                          const AstmReadOptions& options) {
  InputFile in(path);
  in.set_max_line(kMaxAstmLineBytes);
  const auto guess = stream::guess_content(in.peek(4096));
  switch (guess) {
    case stream::ContentGuess::kEmpty:
      throw DataError(in.name() + " is empty; did an upstream command fail?");
    case stream::ContentGuess::kAstm:
    case stream::ContentGuess::kOtherText:
      break;
    case stream::ContentGuess::kAltaStream:
      throw DataError(in.name() + " is not an ASTM E1392 file: it is an alta stream already");
    case stream::ContentGuess::kUnknown:
      throw DataError(in.name() + " is not an ASTM E1392 file: it is not text");
    default:
      throw DataError(in.name() + " is not an ASTM E1392 file: " + stream::describe_guess(guess));
  }
  ParsedHeader p;
  parse_header(in, p);
  const Layout& l = *p.layout;

  stream::Header h;
  h.parametrization = param::Parametrization::kSphericalTlPlTvPv;
  h.dim_in = 4;
  h.output_kind = l.family == Family::kRgb    ? param::OutputKind::kRgb
                  : l.family == Family::kXyz  ? param::OutputKind::kXyz
                  : l.family == Family::kBrdf ? param::OutputKind::kLuminance
                                              : param::OutputKind::kSpectral;
  h.units = param::Units::kPerSteradian;
  h.dim_out = l.values;
  h.wavelengths = l.wavelengths;
  const std::string stem = file_stem(path);
  h.metadata.push_back({"SAMPLE", "\"" + p.sample_name.value_or(stem) + "\""});
  h.metadata.push_back(
      {"ORIGIN", "\"ASTM E1392 file " + (path == "-" ? std::string("stdin") : path) + "\""});
  h.metadata.insert(h.metadata.end(), p.entries.begin(), p.entries.end());
  try {
    h.validate();
  } catch (const DataError& e) {
    throw DataError(in.name() + ": " + e.what());
  }

  AstmReadSummary summary;
  summary.num_points = p.num_points;
  for (const auto& c : l.columns) summary.columns.push_back(c.name);
  summary.output_kind = h.output_kind;
  summary.values = l.values;
  summary.three_angles = l.three_angles;
  summary.angle_unit = options.angle_unit.value_or(AngleUnit::kRadians);
  sink.begin(h);
  read_rows(in, p, summary.angle_unit, !options.angle_unit.has_value(), sink, summary);
  sink.finish();
  return summary;
}

}  // namespace alta::io
