#include "model/alta_function.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <span>

#include "alta/error.h"
#include "alta/param/parametrization.h"
#include "alta/rational/basis.h"
#include "alta/stream/header.h"
#include "io/input_file.h"
#include "util/text.h"

namespace alta::model {
namespace {

// ALTA's plugin names and the components that compute the same function.
const std::map<std::string, std::string>& plugin_components() {
  static const std::map<std::string, std::string> m{
      {"nonlinear_function_diffuse", "lambert"},
      {"nonlinear_function_blinn", "blinn"},
      {"nonlinear_function_beckmann", "beckmann"},
      {"nonlinear_function_retroblinn", "retro-blinn"},
      {"nonlinear_function_retrobeckmann", "retro-beckmann"},
      {"nonlinear_fresnel_retroschlick", "retro-schlick"},
      {"nonlinear_fresnel_schlick", "schlick"},
  };
  return m;
}

// ALTA's parameter names that differ from the components' beyond case.
std::string component_parameter(const std::string& alta_name) {
  if (util::iequals(alta_name, "a")) return "alpha";
  if (util::iequals(alta_name, "R")) return "f0";
  return alta_name;
}

struct Block {
  std::string function;
  std::size_t line = 0;
  std::vector<std::pair<std::string, double>> values;  // in file order
  // A rational_function block: its box, term counts (#NP and #NQ, which
  // ALTA's Chebyshev and Legendre plugins repeat before every channel's
  // rows) and rows of exponents and a coefficient, with their lines.
  std::vector<double> min, max;
  std::vector<std::pair<char, int>> counts;  // ('P' or 'Q', n) in file order
  std::vector<std::pair<std::size_t, std::vector<double>>> rows;
};

constexpr const char* kRational = "rational_function";

// The numbers of a line, or nullopt at the first that is none.
std::optional<std::vector<double>> numbers(std::string_view t) {
  std::vector<double> v;
  while (!(t = util::trim(t)).empty()) {
    const auto sp = t.find_first_of(" \t");
    const std::string_view tok = t.substr(0, sp);
    double x = 0;
    const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), x);
    if (ec != std::errc() || ptr != tok.data() + tok.size() || !std::isfinite(x))
      return std::nullopt;
    v.push_back(x);
    t = sp == std::string_view::npos ? std::string_view() : t.substr(sp);
  }
  return v;
}

// The basis of ALTA's rational plugin that #CMD's --func names (a plugin
// name or a library path): rational_function (ALTA's core, monomials),
// rational_function_legendre, rational_function_chebychev.
rational::Basis rational_basis(const std::string& cmd, const std::string& file) {
  std::string plugin = "rational_function";
  const auto at = cmd.find("--func");
  if (at != std::string::npos) {
    std::string_view rest = util::trim(std::string_view(cmd).substr(at + 6));
    plugin = std::string(rest.substr(0, rest.find_first_of(" \t")));
    if (const auto slash = plugin.find_last_of('/'); slash != std::string::npos)
      plugin = plugin.substr(slash + 1);
    if (plugin.rfind("lib", 0) == 0) plugin = plugin.substr(3);
    if (const auto dot = plugin.find('.'); dot != std::string::npos) plugin.resize(dot);
  }
  if (plugin == "rational_function") return rational::Basis::kMonomial;
  if (plugin == "rational_function_legendre") return rational::Basis::kLegendre;
  if (plugin == "rational_function_chebychev") return rational::Basis::kChebyshev;
  throw DataError(file + ": its #CMD names ALTA's " + in_quotes(plugin) +
                  ", a rational function of a basis alta does not have; alta reads "
                  "rational_function (monomials), rational_function_legendre and "
                  "rational_function_chebychev");
}

// ALTA's rational function block as a rational model: for every channel,
// #NP rows of the numerator then #NQ rows of the denominator, each the
// exponents of one term (in ALTA's order, which is alta's) and its
// coefficient, of t = 2 ((u - min) / (max - min) - 0.5), the coordinates
// mapped from the block's box to [-1, 1] as alta's rational functions are.
Model read_rational_block(const Block& b, int dim_in, int channels,
                          param::Parametrization parametrization, rational::Basis basis,
                          const std::string& file) {
  const auto where = [&](std::size_t line) { return file + " line " + std::to_string(line); };
  if (b.min.size() != static_cast<std::size_t>(dim_in) ||
      b.max.size() != static_cast<std::size_t>(dim_in))
    throw DataError(where(b.line) + ": rational_function needs #MIN and #MAX of " +
                    std::to_string(dim_in) + " numbers each (#DIM), not " +
                    std::to_string(b.min.size()) + " and " + std::to_string(b.max.size()));
  int np = -1, nq = -1;
  for (const auto& [which, n] : b.counts) {
    int& slot = which == 'P' ? np : nq;
    if (n < 1 || (slot >= 0 && slot != n))
      throw DataError(where(b.line) + ": rational_function's #N" + std::string(1, which) + " " +
                      std::to_string(n) +
                      (n < 1 ? " is not a count of terms" : " differs from an earlier one"));
    slot = n;
  }
  if (np < 0 || nq < 0)
    throw DataError(where(b.line) + ": rational_function needs #NP and #NQ, its term counts");
  const std::size_t want = static_cast<std::size_t>(np + nq) * static_cast<std::size_t>(channels);
  if (b.rows.size() != want)
    throw DataError(where(b.line) + ": rational_function has " + std::to_string(b.rows.size()) +
                    " rows; " + std::to_string(channels) + " channels of " + std::to_string(np) +
                    " + " + std::to_string(nq) + " terms make " + std::to_string(want));
  rational::RationalFunction f(basis, dim_in, channels, np, nq, b.min, b.max);
  const rational::BasisFunctions terms(basis, dim_in, std::max(np, nq));
  std::size_t r = 0;
  for (int c = 0; c < channels; ++c)
    for (int part = 0; part < 2; ++part) {
      const std::span<double> to = part == 0 ? f.numerator(c) : f.denominator(c);
      for (std::size_t j = 0; j < to.size(); ++j, ++r) {
        const auto& [line, row] = b.rows[r];
        if (row.size() != static_cast<std::size_t>(dim_in) + 1)
          throw DataError(where(line) + ": a row of rational_function holds " +
                          std::to_string(dim_in) + " exponents and a coefficient, not " +
                          std::to_string(row.size()) + " numbers");
        const auto e = terms.exponents(static_cast<int>(j));
        for (int k = 0; k < dim_in; ++k)
          if (row[static_cast<std::size_t>(k)] != e[static_cast<std::size_t>(k)]) {
            std::string want_e;
            for (int x : e) want_e += (want_e.empty() ? "" : " ") + std::to_string(x);
            throw DataError(where(line) + ": term " + std::to_string(j + 1) + " of " +
                            (part == 0 ? "the numerator" : "the denominator") +
                            " has other exponents than ALTA's order gives it (" + want_e + ")");
          }
        to[j] = row.back();
      }
    }
  auto m = Model::from_rational(parametrization, std::move(f));
  m.origin().history.push_back("ALTA function file " + file);
  return m;
}

}  // namespace

Model read_alta_function(io::InputFile& in) {
  std::vector<Block> blocks;
  int dim_in = 0, channels = 0;
  std::string cmd, param_in;
  std::string_view line;
  const auto bad_line = [&](const std::string& what) {
    return DataError(in.name() + " line " + std::to_string(in.line_number()) + ": " + what);
  };
  while (in.next_line(line)) {
    std::string_view t = util::trim(line);
    if (t.empty()) continue;
    if (t.substr(0, 5) == "#FUNC") {
      Block b;
      b.function = std::string(util::trim(t.substr(5)));
      b.line = in.line_number();
      blocks.push_back(std::move(b));
      continue;
    }
    if (t.substr(0, 4) == "#DIM") {
      std::string_view r = util::trim(t.substr(4));
      const auto sp = r.find_first_of(" \t");
      std::from_chars(r.data(), r.data() + (sp == std::string_view::npos ? r.size() : sp), dim_in);
      std::string_view out = sp == std::string_view::npos ? r : util::trim(r.substr(sp));
      std::from_chars(out.data(), out.data() + out.size(), channels);
      continue;
    }
    if (t.substr(0, 4) == "#CMD") cmd = std::string(t.substr(4));
    if (t.substr(0, 9) == "#PARAM_IN") param_in = std::string(util::trim(t.substr(9)));
    const bool rational = !blocks.empty() && blocks.back().function == kRational;
    if (rational && t.front() == '#') {
      Block& b = blocks.back();
      const std::string_view key = t.substr(0, t.find_first_of(" \t"));
      const auto v = numbers(t.substr(key.size()));
      if (key == "#MIN" || key == "#MAX") {
        if (!v) throw bad_line(std::string(key) + " holds a value that is not a finite number");
        (key == "#MIN" ? b.min : b.max) = *v;
      } else if (key == "#NP" || key == "#NQ") {
        if (!v || v->size() != 1 || (*v)[0] != std::floor((*v)[0]) || (*v)[0] > 1e6)
          throw bad_line(std::string(key) + " needs one count of terms");
        b.counts.emplace_back(key[2], static_cast<int>((*v)[0]));
      }
      continue;
    }
    if (rational) {
      auto v = numbers(t);
      if (!v) throw bad_line("a row of rational_function holds a value that is not a number");
      blocks.back().rows.emplace_back(in.line_number(), std::move(*v));
      continue;
    }
    if (t.front() == '#') continue;  // other header lines
    if (blocks.empty())
      throw DataError(in.name() + " line " + std::to_string(in.line_number()) +
                      ": a value before any #FUNC block");
    const auto sp = t.find_first_of(" \t");
    if (sp == std::string_view::npos)
      throw DataError(in.name() + " line " + std::to_string(in.line_number()) +
                      ": expected 'name value'");
    std::string_view num = util::trim(t.substr(sp));
    double v = 0;
    auto [ptr, ec] = std::from_chars(num.data(), num.data() + num.size(), v);
    if (ec != std::errc() || ptr != num.data() + num.size())
      throw DataError(in.name() + " line " + std::to_string(in.line_number()) + ": " +
                      in_quotes(std::string(num)) + " is not a number");
    // As a model file's parameters must be (from_chars reads "nan" and
    // "inf" too): a model that cannot be evaluated or written back is no
    // model.
    if (!std::isfinite(v))
      throw DataError(in.name() + " line " + std::to_string(in.line_number()) + ": " +
                      in_quotes(std::string(num)) + " is not a finite number");
    blocks.back().values.emplace_back(std::string(t.substr(0, sp)), v);
  }
  if (channels < 1) throw DataError(in.name() + " has no #DIM line giving its number of channels");
  if (channels > stream::kMaxDimOut)
    throw DataError(in.name() + ": a model needs 1 to " + std::to_string(stream::kMaxDimOut) +
                    " channels, not " + std::to_string(channels));
  if (blocks.empty()) throw DataError(in.name() + " has no #FUNC block");
  for (const Block& b : blocks) {
    if (b.function != kRational) continue;
    if (blocks.size() > 1)
      throw DataError(in.name() + " line " + std::to_string(b.line) +
                      ": a rational_function block is the whole of a model, and this file has " +
                      std::to_string(blocks.size()) + " blocks");
    if (dim_in < 1 || dim_in > stream::kMaxDimIn)
      throw DataError(in.name() + " has no #DIM line giving its number of coordinates");
    const auto p = param_in.empty() ? param::Parametrization::kUnknownInput
                                    : param::parse_parametrization(param_in);
    if (!p)
      throw DataError(in.name() + ": its #PARAM_IN " + in_quotes(param_in) +
                      " is no parametrization alta knows");
    return read_rational_block(b, dim_in, channels, *p, rational_basis(cmd, in.name()), in.name());
  }

  std::vector<Term> terms;
  std::vector<ComponentInstance> pending_factors;
  for (const Block& b : blocks) {
    auto it = plugin_components().find(b.function);
    if (it == plugin_components().end())
      throw DataError(in.name() + " line " + std::to_string(b.line) + ": ALTA's " +
                      in_quotes(b.function) + " has no alta component; alta reads " +
                      "nonlinear_function_diffuse, _blinn, _beckmann, _retroblinn, "
                      "_retrobeckmann and nonlinear_fresnel_schlick, _retroschlick");
    const Component* c = find_component(it->second);
    if (!c) throw Error(ExitCode::kInternal, "internal: component " + it->second + " missing");
    // ALTA writes every parameter of channel 0, then of channel 1, ...
    const std::size_t n = c->info().parameters.size();
    if (b.values.size() != n * static_cast<std::size_t>(channels))
      throw DataError(in.name() + " line " + std::to_string(b.line) + ": " + b.function + " has " +
                      std::to_string(b.values.size()) + " values; " + std::to_string(n) +
                      " parameters for " + std::to_string(channels) + " channels make " +
                      std::to_string(n * static_cast<std::size_t>(channels)));
    ComponentInstance inst;
    inst.component = c;
    for (std::size_t k = 0; k < n; ++k) {
      const auto& info = c->info().parameters[k];
      Parameter p;
      p.name = info.name;
      p.lower = info.lower;
      p.upper = info.upper;
      for (int ch = 0; ch < channels; ++ch) {
        const auto& [name, value] = b.values[static_cast<std::size_t>(ch) * n + k];
        if (!util::iequals(component_parameter(name), info.name))
          throw DataError(in.name() + ": " + b.function + " parameter " + in_quotes(name) +
                          " where " + info.name + " was expected");
        p.values.push_back(value);
      }
      bool equal = true;
      for (double v : p.values) equal &= v == p.values[0];
      if (equal && !info.per_channel) p.values.resize(1);
      inst.parameters.push_back(std::move(p));
    }
    if (c->info().kind == ComponentKind::kFactor) {
      // ALTA's Fresnel plugins multiply the function that follows them.
      pending_factors.push_back(std::move(inst));
      continue;
    }
    Term term;
    term.factors.push_back(std::move(inst));
    for (auto& f : pending_factors) term.factors.push_back(std::move(f));
    pending_factors.clear();
    terms.push_back(std::move(term));
  }
  if (!pending_factors.empty())
    throw DataError(in.name() + ": a Fresnel block is not followed by the function it multiplies");
  auto m = Model::from_terms(std::move(terms), channels);
  m.origin().history.push_back("ALTA function file " + in.name());
  return m;
}

}  // namespace alta::model
