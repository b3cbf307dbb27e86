#include "alta/io/table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>

#include "alta/error.h"
#include "io/input_file.h"
#include "stream/sniff.h"
#include "util/text.h"

namespace alta::io {
namespace {

using param::Parametrization;

constexpr double kDegree = std::numbers::pi / 180;
constexpr int kThetaL = 0, kPhiL = 1, kThetaV = 2, kPhiV = 3;

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string line_ref(const InputFile& in) {
  return in.name() + " line " + std::to_string(in.line_number());
}

}  // namespace

std::string table_delimiter_name(char d) {
  switch (d) {
    case '\t':
      return "tabs";
    case ',':
      return "commas";
    case ';':
      return "semicolons";
    default:
      return "blanks";
  }
}

std::string describe(const TableReadSummary& s) {
  std::string mapping;
  for (const auto& m : s.mapping) mapping += (mapping.empty() ? "" : ", ") + m;
  return "read " + std::to_string(s.rows) + (s.rows == 1 ? " row" : " rows") +
         (s.selected != s.rows ? " (" + std::to_string(s.selected) + " selected)" : "") +
         (s.header_row ? " after a header row" : "") +
         (s.names_from_comment ? ", columns named by the last comment line" : "") +
         ", fields separated by " + table_delimiter_name(s.delimiter) + ": " + mapping;
}

std::optional<char> parse_table_delimiter(std::string_view name) {
  static constexpr std::pair<std::string_view, char> kNames[] = {
      {"comma", ','}, {"tab", '\t'}, {"semicolon", ';'}, {"blank", ' '}};
  for (const auto& [n, c] : kNames)
    if (n == name) return c;
  return std::nullopt;
}

std::optional<double> parse_wavelength_unit(std::string_view name) {
  if (name == "nm") return 1.0;
  if (name == "um" || name == "\u00b5m") return 1000.0;
  return std::nullopt;
}

namespace {

char guess_delimiter(std::string_view line) {
  for (char d : {'\t', ',', ';'})
    if (line.find(d) != std::string_view::npos) return d;
  return ' ';
}

// The fields of one line. A quoted field's text is kept in `owned_` when
// it holds a doubled quote, so that fields stay views.
class Fields {
 public:
  // Throws DataError(where + ...) for a quote that is not closed.
  void split(std::string_view line, char delimiter, const std::string& where) {
    fields_.clear();
    owned_.clear();
    const bool runs = delimiter == ' ';
    const auto is_delimiter = [&](char c) { return runs ? blank(c) : c == delimiter; };
    const auto is_padding = [&](char c) { return blank(c) && !is_delimiter(c); };
    const std::size_t n = line.size();
    std::size_t i = 0;
    if (runs) {
      while (i < n && blank(line[i])) ++i;
      if (i == n) return;
    }
    for (;;) {
      while (i < n && is_padding(line[i])) ++i;
      std::string_view field;
      if (i < n && line[i] == '"') {
        std::string text;
        std::size_t k = i + 1;
        for (;; ++k) {
          if (k >= n) throw DataError(where + ": a quoted field has no closing quote");
          if (line[k] != '"') {
            text += line[k];
          } else if (k + 1 < n && line[k + 1] == '"') {
            text += '"';
            ++k;
          } else {
            break;
          }
        }
        if (text.size() == k - i - 1) {
          field = line.substr(i + 1, k - i - 1);
        } else {
          owned_.push_back(std::move(text));
          field = owned_.back();
        }
        i = k + 1;
        while (i < n && is_padding(line[i])) ++i;
        if (i < n && !is_delimiter(line[i]))
          throw DataError(where + ": text after a quoted field's closing quote");
      } else {
        std::size_t k = i;
        while (k < n && !is_delimiter(line[k])) ++k;
        field = trim_blanks(line.substr(i, k - i));
        i = k;
      }
      fields_.push_back(field);
      if (i >= n) break;
      if (runs) {
        while (i < n && blank(line[i])) ++i;
        if (i == n) break;
      } else {
        ++i;  // past the delimiter; at the end, an empty last field
      }
    }
    // A delimiter at the end of a line ends the last field; it opens none.
    if (!runs && fields_.size() > 1 && fields_.back().empty() && line.back() == delimiter)
      fields_.pop_back();
  }
  std::size_t size() const { return fields_.size(); }
  std::string_view operator[](std::size_t k) const { return fields_[k]; }
  const std::vector<std::string_view>& all() const { return fields_; }

 private:
  std::vector<std::string_view> fields_;
  std::deque<std::string> owned_;  // a deque: its strings stay where they are
};

// A line names columns when a field of it is text: not empty (a row may
// leave a field empty) and not a number.
bool names_columns(const Fields& f) {
  for (auto field : f.all()) {
    double v = 0;
    if (!field.empty() && util::read_number_field(field, v) == util::NumberField::kNotANumber)
      return true;
  }
  return false;
}

bool is_position(std::string_view ref) {
  return !ref.empty() && std::all_of(ref.begin(), ref.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

// Whether the first line is a header row. It is one when it names
// columns and a column is asked for by name; with positions only, when a
// column asked for holds text there, which no row may. A first row of
// numbers with a text column the reader does not use ("0,10,s,1") is a
// row, not a header to lose.
bool is_header_row(const Fields& f, const TableReadOptions& o) {
  if (!names_columns(f)) return false;
  std::vector<const ColumnRef*> refs;
  for (const auto& [_, ref] : o.coordinates) refs.push_back(&ref);
  for (const auto& ref : o.values) refs.push_back(&ref);
  for (const auto& ref : o.sigmas) refs.push_back(&ref);
  if (o.lambda) refs.push_back(&*o.lambda);
  for (const ColumnRef* ref : refs) {
    if (!is_position(*ref)) return true;
    const std::size_t k = std::stoul(ref->substr(0, 9));
    double v = 0;
    if (k >= 1 && k <= f.size() &&
        util::read_number_field(f[k - 1], v) == util::NumberField::kNotANumber && !f[k - 1].empty())
      return true;
  }
  return false;
}

// The names the spherical parametrization's coordinates also go by in
// lab files: the light's incidence and the view's reflection/scatter.
std::optional<int> spherical_alias(std::string_view name) {
  static constexpr std::pair<std::string_view, int> kAliases[] = {
      {"theta_i", kThetaL}, {"phi_i", kPhiL}, {"theta_o", kThetaV}, {"phi_o", kPhiV},
      {"theta_r", kThetaV}, {"phi_r", kPhiV}, {"theta_s", kThetaV}, {"phi_s", kPhiV}};
  for (const auto& [alias, k] : kAliases)
    if (util::iequals(alias, name)) return k;
  return std::nullopt;
}

std::string known_names(Parametrization p) {
  std::string s;
  for (const auto& c : param::coordinates(p)) s += (s.empty() ? "" : ", ") + std::string(c.name);
  if (p == Parametrization::kSphericalTlPlTvPv) s += " (or theta_i, phi_i, theta_o, phi_o)";
  return s + ", value, sigma, lambda";
}

// Where each mapped column is, once the first row says how many there are.
struct Resolved {
  std::vector<int> coordinate_column;  // per coordinate, -1 for none
  std::vector<std::size_t> value_columns;
  std::vector<std::size_t> sigma_columns;  // one per value column, or none
  int lambda_column = -1;
  std::vector<std::pair<std::size_t, std::string>> select;  // column, value
  std::size_t columns = 0;
};

class ColumnResolver {
 public:
  ColumnResolver(const std::vector<std::string>& names, std::size_t columns)
      : names_(names), columns_(columns) {}

  std::size_t operator()(const ColumnRef& ref, const std::string& role) const {
    if (is_position(ref)) {
      std::size_t k = 0;
      for (char c : ref)
        k = std::min<std::size_t>(k * 10 + static_cast<std::size_t>(c - '0'), 1u << 30);
      if (k == 0 || k > columns_)
        throw UsageError(role + " is column " + ref + ", but the table has " +
                         std::to_string(columns_) + " column" + (columns_ == 1 ? "" : "s") + " (" +
                         field("columns") + ")");
      return k - 1;
    }
    if (names_.empty())
      throw UsageError(role + " is column " + in_quotes(ref) +
                       ", but the table names no columns (no header row); give its position (" +
                       field("columns") + ")");
    std::optional<std::size_t> found;
    for (std::size_t k = 0; k < names_.size(); ++k) {
      if (!util::iequals(names_[k], ref)) continue;
      if (found)
        throw UsageError(role + " is column " + in_quotes(ref) +
                         ", but the table has two columns of that name (" +
                         std::to_string(*found + 1) + " and " + std::to_string(k + 1) +
                         "); give its position (" + field("columns") + ")");
      found = k;
    }
    if (!found) {
      std::string list;
      for (const auto& n : names_) list += (list.empty() ? "" : ", ") + in_quotes(n);
      throw UsageError(role + " is column " + in_quotes(ref) + ", but the table has no such " +
                       "column; its columns are " + list + " (" + field("columns") + ")");
    }
    return *found;
  }

 private:
  const std::vector<std::string>& names_;
  std::size_t columns_;
};

Resolved resolve(const TableReadOptions& o, const std::vector<std::string>& names,
                 std::size_t columns) {
  Resolved r;
  r.columns = columns;
  const ColumnResolver column(names, columns);
  const auto coords = param::coordinates(o.parametrization);
  r.coordinate_column.assign(coords.size(), -1);
  for (const auto& [k, ref] : o.coordinates)
    r.coordinate_column[static_cast<std::size_t>(k)] =
        static_cast<int>(column(ref, std::string(coords[static_cast<std::size_t>(k)].name)));
  for (const auto& ref : o.values) r.value_columns.push_back(column(ref, "value"));
  for (const auto& ref : o.sigmas) r.sigma_columns.push_back(column(ref, "sigma"));
  if (o.lambda) r.lambda_column = static_cast<int>(column(*o.lambda, "lambda"));
  for (const auto& s : o.select) {
    if (util::iequals(s.column, "lambda")) {
      if (r.lambda_column < 0)
        throw UsageError("a selection of lambda needs a lambda column (" + field("columns") + ")");
      r.select.emplace_back(static_cast<std::size_t>(r.lambda_column), s.value);
    } else {
      r.select.emplace_back(column(s.column, "the selection's column"), s.value);
    }
  }
  return r;
}

bool selected(const Fields& f, const Resolved& r) {
  for (const auto& [k, want] : r.select) {
    const std::string_view have = f[k];
    double a = 0, b = 0;
    if (util::read_number_field(have, a) == util::NumberField::kNumber &&
        util::read_number_field(want, b) == util::NumberField::kNumber) {
      if (std::abs(a - b) > 1e-9 * std::max({std::abs(a), std::abs(b), 1e-300})) return false;
    } else if (have != want) {
      return false;
    }
  }
  return true;
}

// A wavelength from a column name: "400", "400nm", "400 nm".
std::optional<double> wavelength_of_name(std::string_view name) {
  name = trim_blanks(name);
  if (name.size() > 2 && util::iequals(name.substr(name.size() - 2), "nm"))
    name = trim_blanks(name.substr(0, name.size() - 2));
  double v = 0;
  if (util::read_number_field(name, v) != util::NumberField::kNumber || !(v > 0))
    return std::nullopt;
  return v;
}

// The datasets being built, one per wavelength (or a single one).
class Datasets {
 public:
  Datasets(stream::SampleSink& sink, stream::Header header, bool by_wavelength)
      : sink_(sink),
        header_(std::move(header)),
        by_wavelength_(by_wavelength),
        bounds_(header_.has_bounds()) {}

  // lower and upper: the value's interval, with bounds only.
  void push(const double* in, const double* val, const double* lower, const double* upper,
            double lambda_nm) {
    if (!by_wavelength_) {
      if (!begun_) {
        // Begun at the first row, so that a table without one sends nothing.
        sink_.begin(header_);
        single_.reset(header_.dim_in, header_.dim_out, bounds_);
        single_.reserve(kBlock);
        begun_ = true;
      }
      single_.push_back(in, val, lower, upper);
      if (single_.size() == kBlock) {
        sink_.append(single_.view());
        single_.clear();
      }
      return;
    }
    auto [it, fresh] = index_.try_emplace(lambda_nm, blocks_.size());
    if (fresh && blocks_.size() == kMaxTableWavelengths) {
      index_.erase(it);
      throw DataError("more than " + std::to_string(kMaxTableWavelengths) +
                      " wavelengths, a dataset each; is the lambda column the wavelength?");
    }
    if (fresh) {
      blocks_.emplace_back(lambda_nm,
                           stream::SampleBlock(header_.dim_in, header_.dim_out, bounds_));
    }
    blocks_[it->second].second.push_back(in, val, lower, upper);
  }

  // Ends the single dataset, or writes the wavelengths' datasets.
  std::vector<double> finish() {
    std::vector<double> wavelengths;
    if (!by_wavelength_) {
      if (single_.size()) sink_.append(single_.view());
      sink_.finish();
      return wavelengths;
    }
    for (auto& [lambda, block] : blocks_) {
      stream::Header h = header_;
      h.wavelengths = {lambda};
      h.validate();
      sink_.begin(h);
      const auto v = block.view();
      for (std::size_t at = 0; at < v.count; at += kBlock) {
        const std::size_t n = std::min(kBlock, v.count - at);
        const std::size_t out = at * static_cast<std::size_t>(v.dim_out),
                          outs = n * static_cast<std::size_t>(v.dim_out);
        sink_.append({n, v.dim_in, v.dim_out,
                      v.inputs.subspan(at * static_cast<std::size_t>(v.dim_in),
                                       n * static_cast<std::size_t>(v.dim_in)),
                      v.values.subspan(out, outs),
                      bounds_ ? v.lower.subspan(out, outs) : std::span<const double>(),
                      bounds_ ? v.upper.subspan(out, outs) : std::span<const double>()});
      }
      sink_.finish();
      wavelengths.push_back(lambda);
    }
    return wavelengths;
  }

 private:
  static constexpr std::size_t kBlock = stream::kChunkSamples;
  stream::SampleSink& sink_;
  stream::Header header_;
  bool by_wavelength_;
  bool bounds_;
  bool begun_ = false;
  stream::SampleBlock single_;
  std::map<double, std::size_t> index_;
  std::vector<std::pair<double, stream::SampleBlock>> blocks_;
};

void check_options(const TableReadOptions& o) {
  const auto coords = param::coordinates(o.parametrization);
  if (coords.empty())
    throw UsageError(std::string(param::name(o.parametrization)) +
                     " has no named coordinates; a table needs one whose coordinates it maps (" +
                     field("parametrization") + ")");
  std::vector<bool> mapped(coords.size(), false);
  for (const auto& [k, ref] : o.coordinates) {
    if (k < 0 || static_cast<std::size_t>(k) >= coords.size())
      throw UsageError("coordinate " + std::to_string(k) + " is not one of " +
                       std::string(param::name(o.parametrization)) + "'s (" + field("columns") +
                       ")");
    mapped[static_cast<std::size_t>(k)] = true;
  }
  const bool spherical = o.parametrization == Parametrization::kSphericalTlPlTvPv;
  std::string missing;
  bool angles = false;
  for (std::size_t k = 0; k < coords.size(); ++k) {
    if (coords[k].kind != param::CoordinateKind::kNumber && mapped[k]) angles = true;
    if (mapped[k] || (spherical && (k == kPhiL || k == kPhiV))) continue;
    missing += (missing.empty() ? "" : ", ") + std::string(coords[k].name);
  }
  if (!missing.empty())
    throw UsageError("no column for " + missing + " of " +
                     std::string(param::name(o.parametrization)) + " (" + field("columns") +
                     ", e.g. " + std::string(coords[0].name) + "=1)");
  if (o.values.empty())
    throw UsageError("no value column (" + field("columns") + ", e.g. value=5)");
  if (!o.sigmas.empty() && o.sigmas.size() != o.values.size())
    throw UsageError(std::to_string(o.sigmas.size()) + " sigma column" +
                     (o.sigmas.size() == 1 ? "" : "s") + " for " + std::to_string(o.values.size()) +
                     " value column" + (o.values.size() == 1 ? "" : "s") +
                     ": give one per value, in the same order (" + field("columns") + ")");
  if (angles && !o.angle_unit)
    throw UsageError("a table does not say its angles' unit: say degrees or radians (" +
                     field("angle_unit") + ")");
  if (o.lambda && o.values.size() != 1)
    throw UsageError("a lambda column takes one value column per row, not " +
                     std::to_string(o.values.size()) + " (" + field("columns") + ")");
  const auto kind =
      o.kind.value_or(o.lambda ? param::OutputKind::kSpectral : param::OutputKind::kUnspecified);
  if ((kind == param::OutputKind::kRgb || kind == param::OutputKind::kXyz) && o.values.size() != 3)
    throw UsageError(std::string(param::name(kind)) + " values take 3 value columns, not " +
                     std::to_string(o.values.size()) + " (" + field("kind") + ")");
  if (kind == param::OutputKind::kLuminance && o.values.size() != 1)
    throw UsageError("luminance takes 1 value column, not " + std::to_string(o.values.size()) +
                     " (" + field("kind") + ")");
  if (o.lambda && kind != param::OutputKind::kSpectral)
    throw UsageError("a lambda column makes spectral data, not " + std::string(param::name(kind)) +
                     " (" + field("kind") + ")");
  if (!(o.lambda_to_nm > 0) || !std::isfinite(o.lambda_to_nm))
    throw UsageError("the wavelength unit's factor to nanometres must be positive (" +
                     field("lambda_to_nm") + ")");
  if (o.comment.find_first_of("0123456789+-.\"") != std::string::npos)
    throw UsageError("a comment character cannot start a number or a quoted field (" +
                     field("comment") + ")");
}

}  // namespace

void parse_table_columns(std::string_view spec, TableReadOptions& o) {
  const auto coords = param::coordinates(o.parametrization);
  std::size_t at = 0;
  if (util::trim(spec).empty())
    throw UsageError("an empty list of columns (" + field("columns") + ")");
  while (at <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', at), spec.size());
    const std::string_view item = util::trim(spec.substr(at, comma - at));
    at = comma + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == item.size())
      throw UsageError("columns are given as NAME=COLUMN, not " + in_quotes(std::string(item)) +
                       " (" + field("columns") + ")");
    const std::string name(util::trim(item.substr(0, eq)));
    const std::string ref(util::trim(item.substr(eq + 1)));
    if (util::iequals(name, "value") || util::iequals(name, "sigma")) {
      auto& list = util::iequals(name, "value") ? o.values : o.sigmas;
      const std::size_t dash = ref.find('-');
      if (dash != std::string::npos && is_position(ref.substr(0, dash)) &&
          is_position(ref.substr(dash + 1))) {
        const int from = std::stoi(ref.substr(0, std::min<std::size_t>(dash, 9)));
        const int to = std::stoi(ref.substr(dash + 1, 9));
        if (from < 1 || to < from || to - from >= 65536)
          throw UsageError(name + "=" + ref + " is not a run of columns FIRST-LAST (" +
                           field("columns") + ")");
        for (int k = from; k <= to; ++k) list.push_back(std::to_string(k));
      } else {
        list.push_back(ref);
      }
      continue;
    }
    if (util::iequals(name, "lambda")) {
      if (o.lambda) throw UsageError("two lambda columns (" + field("columns") + ")");
      o.lambda = ref;
      continue;
    }
    std::optional<int> k = param::find_coordinate(o.parametrization, name);
    if (!k && o.parametrization == Parametrization::kSphericalTlPlTvPv) k = spherical_alias(name);
    if (!k)
      throw UsageError(std::string(param::name(o.parametrization)) + " has no coordinate " +
                       in_quotes(name) + "; columns name " + known_names(o.parametrization) + " (" +
                       field("columns") + ")");
    for (const auto& [have, _] : o.coordinates)
      if (have == *k)
        throw UsageError("two columns for " +
                         std::string(coords[static_cast<std::size_t>(*k)].name) + " (" +
                         field("columns") + ")");
    o.coordinates.emplace_back(*k, ref);
  }
}

TableReadSummary read_table(const std::string& path, stream::SampleSink& sink,
                            const TableReadOptions& o) {
  check_options(o);
  InputFile in(path);
  in.set_max_line(kMaxTableLineBytes);
  const auto guess = stream::guess_content(in.peek(4096));
  if (guess == stream::ContentGuess::kEmpty)
    throw DataError(in.name() + " is empty; did an upstream command fail?");
  if (guess == stream::ContentGuess::kAltaStream)
    throw DataError(in.name() + " is not a table: it is an alta stream already");
  if (guess == stream::ContentGuess::kUnknown || guess == stream::ContentGuess::kOpenExr ||
      guess == stream::ContentGuess::kMerlBinary || guess == stream::ContentGuess::kRglTensor)
    throw DataError(in.name() + " is not a table: it is not text; " +
                    stream::describe_guess(guess));

  TableReadSummary summary;
  const Parametrization p = o.parametrization;
  const auto coords = param::coordinates(p);
  const bool spherical = p == Parametrization::kSphericalTlPlTvPv;
  const double angle_factor = o.angle_unit == AngleUnit::kDegrees ? kDegree : 1.0;

  Fields fields;
  std::vector<std::string> comments;  // before the rows, for metadata and names
  std::size_t comment_bytes = 0;
  std::optional<Resolved> r;
  std::optional<Datasets> out;
  std::vector<double> pos(coords.size()), val(o.values.size()), lower(val.size()),
      upper(val.size());
  std::string_view line;
  char delimiter = o.delimiter;
  bool first = true;
  stream::Header h;

  const auto start = [&](std::size_t columns) {
    if (!summary.header_row && !comments.empty()) {
      // Names from the last comment line, when it has a field per column.
      Fields named;
      const std::string& last = comments.back();
      for (char d : {delimiter, ' '}) {
        named.split(last, d, line_ref(in));
        if (named.size() == columns && names_columns(named)) {
          summary.names.assign(named.all().begin(), named.all().end());
          summary.names_from_comment = true;
          break;
        }
      }
    }
    r = resolve(o, summary.names, columns);
    h.parametrization = p;
    h.dim_in = static_cast<int>(coords.size());
    h.dim_out = static_cast<int>(o.values.size());
    h.output_kind =
        o.kind.value_or(o.lambda ? param::OutputKind::kSpectral : param::OutputKind::kUnspecified);
    h.units = o.units;
    if (!o.sigmas.empty()) h.confidence = stream::Confidence::kSymmetric;
    if (h.output_kind == param::OutputKind::kSpectral && !o.lambda) {
      for (std::size_t k : r->value_columns) {
        const auto w =
            k < summary.names.size() ? wavelength_of_name(summary.names[k]) : std::nullopt;
        if (!w)
          throw UsageError(
              "spectral values without a lambda column need value columns named by "
              "their wavelengths (\"400nm\"); column " +
              std::to_string(k + 1) + " is not (" + field("kind") + ")");
        h.wavelengths.push_back(*w * o.lambda_to_nm);
      }
    }
    h.metadata.push_back({"SAMPLE", "\"" + file_stem(path) + "\""});
    h.metadata.push_back(
        {"ORIGIN", "\"table " + (path == "-" ? std::string("stdin") : path) + "\""});
    std::string mapping;
    const auto describe = [&](std::string_view role, std::size_t k) {
      std::string s = std::string(role) + "=" + std::to_string(k + 1);
      if (k < summary.names.size()) s += " (" + summary.names[k] + ")";
      summary.mapping.push_back(s);
      mapping += (mapping.empty() ? "" : ", ") + s;
    };
    for (std::size_t k = 0; k < coords.size(); ++k)
      if (r->coordinate_column[k] >= 0)
        describe(coords[k].name, static_cast<std::size_t>(r->coordinate_column[k]));
    for (std::size_t k : r->value_columns) describe("value", k);
    for (std::size_t k : r->sigma_columns) describe("sigma", k);
    if (r->lambda_column >= 0) describe("lambda", static_cast<std::size_t>(r->lambda_column));
    if (o.angle_unit) mapping += o.angle_unit == AngleUnit::kDegrees ? "; degrees" : "; radians";
    h.metadata.push_back({"COLUMNS", mapping});
    for (const auto& s : o.select) h.metadata.push_back({"SELECT", s.column + "=" + s.value});
    for (const auto& c : comments) h.metadata.push_back({"COMMENT", c});
    if (!o.lambda) {
      try {
        h.validate();
      } catch (const DataError& e) {
        throw DataError(in.name() + ": " + e.what());
      }
    }
    out.emplace(sink, h, o.lambda.has_value());
  };

  while (in.next_line(line)) {
    const std::string_view t = trim_blanks(line);
    if (t.empty()) continue;
    if (o.comment.find(t.front()) != std::string::npos) {
      ++summary.comment_lines;
      if (!r) {
        std::string_view c = t;
        while (!c.empty() && o.comment.find(c.front()) != std::string::npos) c.remove_prefix(1);
        c = trim_blanks(c);
        comment_bytes += c.size();
        if (comment_bytes > kMaxTableHeaderBytes)
          throw DataError(in.name() + ": more than " + std::to_string(kMaxTableHeaderBytes >> 20) +
                          " MiB of comment lines before the first row; is it a table?");
        comments.emplace_back(c);
      }
      continue;
    }
    if (first) {
      first = false;
      if (!delimiter) delimiter = guess_delimiter(t);
      summary.delimiter = delimiter;
      fields.split(line, delimiter, line_ref(in));
      if (is_header_row(fields, o)) {
        summary.header_row = true;
        summary.names.assign(fields.all().begin(), fields.all().end());
        start(fields.size());
        continue;
      }
    } else {
      fields.split(line, delimiter, line_ref(in));
    }
    if (!r) start(fields.size());
    if (fields.size() != r->columns)
      throw DataError(line_ref(in) + " has " + std::to_string(fields.size()) + " field" +
                      (fields.size() == 1 ? "" : "s") + ", but the table has " +
                      std::to_string(r->columns) + " columns (fields separated by " +
                      table_delimiter_name(delimiter) + ")");
    ++summary.rows;
    if (!selected(fields, *r)) continue;
    ++summary.selected;
    const auto number = [&](std::size_t k, std::string_view role) {
      double v = 0;
      if (const auto f = util::read_number_field(fields[k], v); f != util::NumberField::kNumber)
        throw DataError(line_ref(in) + ": field " + std::to_string(k + 1) + " (" +
                        std::string(role) + ") " + in_quotes(std::string(fields[k])) + " " +
                        std::string(util::problem_of(f)));
      return v;
    };
    for (std::size_t k = 0; k < coords.size(); ++k) {
      const int c = r->coordinate_column[k];
      pos[k] = c < 0 ? 0 : number(static_cast<std::size_t>(c), coords[k].name);
      if (coords[k].kind != param::CoordinateKind::kNumber) {
        summary.largest_angle = std::max(summary.largest_angle, std::abs(pos[k]));
        pos[k] *= angle_factor;
      }
    }
    if (spherical) {
      for (int theta : {kThetaL, kThetaV}) {
        auto& t_k = pos[static_cast<std::size_t>(theta)];
        auto& p_k = pos[static_cast<std::size_t>(theta + 1)];
        if (t_k < 0) {
          t_k = -t_k;
          p_k += std::numbers::pi;
          if (p_k >= 2 * std::numbers::pi) p_k -= 2 * std::numbers::pi;
          ++summary.flipped;
        }
      }
    }
    for (std::size_t k = 0; k < r->value_columns.size(); ++k)
      val[k] = number(r->value_columns[k], "value");
    for (std::size_t k = 0; k < r->sigma_columns.size(); ++k) {
      const std::size_t c = r->sigma_columns[k];
      const double sigma = number(c, "sigma");
      if (sigma < 0)
        throw DataError(line_ref(in) + ": field " + std::to_string(c + 1) + " (sigma) " +
                        in_quotes(std::string(fields[c])) +
                        " is negative, and a standard deviation is not");
      lower[k] = val[k] - sigma;
      upper[k] = val[k] + sigma;
      if (!std::isfinite(lower[k]) || !std::isfinite(upper[k]))
        throw DataError(line_ref(in) + ": the value +- its sigma (field " + std::to_string(c + 1) +
                        ") is beyond the range of double precision");
    }
    double lambda = 0;
    if (r->lambda_column >= 0) {
      lambda = number(static_cast<std::size_t>(r->lambda_column), "lambda") * o.lambda_to_nm;
      if (!(lambda > 0) || !std::isfinite(lambda))
        throw DataError(line_ref(in) + ": field " + std::to_string(r->lambda_column + 1) +
                        " (lambda) " +
                        in_quotes(std::string(fields[static_cast<std::size_t>(r->lambda_column)])) +
                        " is not a positive wavelength");
    }
    try {
      out->push(pos.data(), val.data(), lower.data(), upper.data(), lambda);
    } catch (const DataError& e) {
      throw DataError(line_ref(in) + ": " + e.what());
    }
  }
  if (summary.rows == 0)
    throw DataError(in.name() + (summary.header_row ? " has a header row but no rows"
                                                    : " holds no rows, only comments and blanks"));
  if (summary.selected == 0)
    throw DataError(in.name() + ": no row of " + std::to_string(summary.rows) +
                    " is selected; nothing to read");
  summary.wavelengths = out->finish();
  return summary;
}

}  // namespace alta::io
