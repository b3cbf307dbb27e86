// Rational models in C++, GLSL and GNU Octave. The code is written once, as
// statements in C syntax (every binary operator between spaces; calls to
// sqrt, atan2, abs and alta_select(condition, a, b)), and each language is
// a spelling of it: std:: names for C++, atan for GLSL, element-wise
// operators for Octave, which evaluates every statement on all rows at
// once. The statements repeat libalta's arithmetic operation for operation
// (RationalFunction::evaluate, BasisFunctions, param::from_cartesian), so
// that the double-precision exports agree with alta-eval to rounding.
#include "export/rational.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "alta/error.h"
#include "export/plan.h"

namespace alta::exporter {
namespace {

enum class Language { kCpp, kGlsl, kMatlab };

// Replaces the calls `from(` that are not part of a longer name by `to(`.
std::string renamed_calls(std::string s, const std::string& from, const std::string& to) {
  const std::string pattern = from + "(";
  for (std::size_t at = s.find(pattern); at != std::string::npos; at = s.find(pattern, at)) {
    const char before = at == 0 ? ' ' : s[at - 1];
    const bool part_of_name = std::isalnum(static_cast<unsigned char>(before)) || before == '_' ||
                              before == ':' || before == '.';
    if (part_of_name) {
      at += pattern.size();
      continue;
    }
    s.replace(at, pattern.size(), to + "(");
    at += to.size() + 1;
  }
  return s;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

class Code {
 public:
  explicit Code(Language language) : language_(language) {}

  // A literal that reads back as v (GLSL: with a point, as GLSL wants).
  std::string num(double v) const {
    if (!std::isfinite(v))
      throw DataError(
          "the rational function has a coefficient or bound that is not finite: it "
          "cannot be exported");
    return literal(v, Digits::kShortest,
                   language_ == Language::kGlsl ? Point::kPoint : Point::kAsIs);
  }
  // The column of ones in Octave (so that a constant has one row per
  // sample), 1 elsewhere.
  std::string one(const std::string& like) const {
    return language_ == Language::kMatlab ? "ones(size(" + like + "))" : num(1.0);
  }

  void let(const std::string& name, const std::string& expression) {
    declare(language_ == Language::kCpp ? "const double " : "float ", name, expression);
  }
  void let_bool(const std::string& name, const std::string& expression) {
    declare(language_ == Language::kCpp ? "const bool " : "bool ", name, expression);
  }
  void comment(const std::string& text) {
    text_ += (language_ == Language::kMatlab ? "  % " : "  // ") + text + "\n";
  }
  const std::string& text() const { return text_; }

 private:
  void declare(const std::string& type, const std::string& name, const std::string& e) {
    text_ += "  " + (language_ == Language::kMatlab ? std::string() : type) + name + " = " +
             spelled(e) + ";\n";
  }
  std::string spelled(std::string e) const {
    switch (language_) {
      case Language::kCpp:
        for (const char* f : {"sqrt", "atan2", "abs"})
          e = renamed_calls(e, f, std::string("std::") + f);
        return e;
      case Language::kGlsl:
        return renamed_calls(e, "atan2", "atan");
      case Language::kMatlab:
        e = replaced(e, " * ", " .* ");
        e = replaced(e, " / ", " ./ ");
        e = replaced(e, " && ", " & ");
        return replaced(e, " || ", " | ");
    }
    return e;
  }

  Language language_;
  std::string text_;
};

// The coordinates a directional rational model is a function of, from the
// directions vx ... lz, as param::from_cartesian computes them; names of
// the variables holding them, in the parametrization's order. Empty for a
// parametrization without a translation.
std::vector<std::string> coordinates_from_directions(param::Parametrization p, Code& code) {
  using P = param::Parametrization;
  const std::string tiny = code.num(1e-12), tiny2 = code.num(1e-12 * 1e-12);
  const std::string pi = code.num(std::numbers::pi), minus_pi = code.num(-std::numbers::pi);
  // param's unit_or_normal: vectors unit to 1e-12 stay as they are.
  const auto unit_or_normal = [&](const std::string& v) {
    const std::string x = v + "x", y = v + "y", z = v + "z", n = "n" + v;
    code.let(v + "_s", x + " * " + x + " + " + y + " * " + y + " + " + z + " * " + z);
    code.let_bool(v + "_keep", "abs(" + v + "_s - " + code.num(1.0) + ") <= " + tiny);
    code.let_bool(v + "_zero", v + "_s == " + code.num(0.0));
    code.let(v + "_k", code.num(1.0) + " / sqrt(" + v + "_s)");
    for (const auto& [c, normal] : {std::pair{x, 0.0}, {y, 0.0}, {z, 1.0}})
      code.let(n + c.substr(1), "alta_select(" + v + "_keep, " + c + ", alta_select(" + v +
                                    "_zero, " + code.num(normal) + ", " + v + "_k * " + c + "))");
  };
  // param's angle_of(s, c): atan2 in (-pi, pi].
  const auto angle_of = [&](const std::string& name, const std::string& s, const std::string& c) {
    code.let(name + "_a", "atan2(" + s + ", " + c + ")");
    code.let(name, "alta_select(" + name + "_a == " + minus_pi + ", " + pi + ", " + name + "_a)");
  };
  // param's azimuth(v): 0 along the normal.
  const auto azimuth = [&](const std::string& name, const std::string& x, const std::string& y) {
    angle_of(name + "_angle", y, x);
    code.let(name, "alta_select(" + x + " * " + x + " + " + y + " * " + y + " <= " + tiny2 + ", " +
                       code.num(0.0) + ", " + name + "_angle)");
  };
  const auto polar_angle = [&](const std::string& name, const std::string& x, const std::string& y,
                               const std::string& z) {
    code.let(name, "atan2(sqrt(" + x + " * " + x + " + " + y + " * " + y + "), " + z + ")");
  };
  // param's rusin_of: the half vector's frame, and the difference vector.
  const auto rusin = [&](bool phi_h, bool phi_d) {
    code.comment("Rusinkiewicz's half and difference vectors, as param::from_cartesian");
    unit_or_normal("v");
    unit_or_normal("l");
    code.let("h_sx", "nvx + nlx");
    code.let("h_sy", "nvy + nly");
    code.let("h_sz", "nvz + nlz");
    code.let("h_s2", "h_sx * h_sx + h_sy * h_sy + h_sz * h_sz");
    code.let_bool("h_ok", "h_s2 > " + tiny2);
    code.let("h_k", code.num(1.0) + " / sqrt(h_s2)");
    // V = -L: the unit vector perpendicular to V closest to the normal.
    code.let("h_tx", "-nvz * nvx");
    code.let("h_ty", "-nvz * nvy");
    code.let("h_tz", code.num(1.0) + " - nvz * nvz");
    code.let("h_t2", "h_tx * h_tx + h_ty * h_ty + h_tz * h_tz");
    code.let_bool("h_tok", "h_t2 > " + tiny2);
    code.let("h_tk", code.num(1.0) + " / sqrt(h_t2)");
    for (const auto& [c, last] : {std::pair{"x", 1.0}, {"y", 0.0}, {"z", 0.0}})
      code.let(std::string("h") + c, std::string("alta_select(h_ok, h_k * h_s") + c +
                                         ", alta_select(h_tok, h_tk * h_t" + c + ", " +
                                         code.num(last) + "))");
    code.let("f_s", "sqrt(hx * hx + hy * hy)");
    code.let_bool("f_flat", "f_s <= " + tiny);
    code.let("f_pc", "alta_select(f_flat, " + code.num(1.0) + ", hx / f_s)");
    code.let("f_ps", "alta_select(f_flat, " + code.num(0.0) + ", hy / f_s)");
    code.let("theta_h", "atan2(f_s, hz)");
    if (phi_h) azimuth("phi_h", "hx", "hy");
    code.let("d_x0", "f_pc * nvx + f_ps * nvy");
    code.let("dy", "f_pc * nvy - f_ps * nvx");
    code.let("dx", "hz * d_x0 - f_s * nvz");
    code.let("dz", "f_s * d_x0 + hz * nvz");
    polar_angle("theta_d", "dx", "dy", "dz");
    if (phi_d) azimuth("phi_d", "dx", "dy");
  };
  switch (p) {
    case P::kCartesian:
      return {"vx", "vy", "vz", "lx", "ly", "lz"};
    case P::kRusinThTdPd:
      rusin(false, true);
      return {"theta_h", "theta_d", "phi_d"};
    case P::kRusinThPhTdPd:
      rusin(true, true);
      return {"theta_h", "phi_h", "theta_d", "phi_d"};
    case P::kRusinThTd:
      rusin(false, false);
      return {"theta_h", "theta_d"};
    case P::kIsotropicTvTlDphi:
      code.comment("elevations and azimuth difference, as param::from_cartesian");
      unit_or_normal("v");
      unit_or_normal("l");
      polar_angle("theta_v", "nvx", "nvy", "nvz");
      polar_angle("theta_l", "nlx", "nly", "nlz");
      code.let("a2", "nvx * nvx + nvy * nvy");
      code.let("b2", "nlx * nlx + nly * nly");
      code.let_bool("no_turn", "a2 <= " + tiny2 + " || b2 <= " + tiny2);
      code.let("turn_k", code.num(1.0) + " / sqrt(a2 * b2)");
      code.let("turn_c", "(nvx * nlx + nvy * nly) * turn_k");
      code.let("turn_s", "(nvx * nly - nvy * nlx) * turn_k");
      angle_of("turn", "turn_s", "turn_c");
      code.let("dphi", "alta_select(no_turn, " + code.num(0.0) + ", turn)");
      return {"theta_v", "theta_l", "dphi"};
    default:
      return {};
  }
}

std::string supported_parametrizations() {
  return "CARTESIAN, RUSIN_TH_TD_PD, RUSIN_TH_PH_TD_PD, RUSIN_TH_TD, ISOTROPIC_TV_TL_DPHI";
}

// f0 ... f{C-1} from the coordinates named u, as RationalFunction::evaluate.
void rational_function(const rational::RationalFunction& f, const std::vector<std::string>& u,
                       Code& code) {
  const auto& basis = f.basis_functions();
  const int dim = f.dim_in();
  code.comment("the coordinates on the unit box, and the 1-D " +
               std::string(rational::name(f.basis())) + " polynomials");
  const auto b = [](int k, int n) { return "b" + std::to_string(k) + "_" + std::to_string(n); };
  // Only the 1-D values some term uses, and those their recurrences need
  // (libalta computes them all, up to the largest degree, to no effect on
  // the terms): a C++ compiler would warn of the others.
  std::vector<int> used_degree(static_cast<std::size_t>(dim), 0);
  for (int j = 1; j < basis.size(); ++j) {
    int& d = used_degree[static_cast<std::size_t>(basis.factor_coordinate(j))];
    d = std::max(d, basis.factor_degree(j));
  }
  for (int k = 0; k < dim; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const int top = used_degree[ks];
    if (top == 0) continue;
    const std::string t = "t" + std::to_string(k);
    code.let(t, "(" + u[ks] + " - " + code.num(f.center()[ks]) + ") * " +
                    code.num(f.inverse_half_width()[ks]));
    if (top >= 2 && f.basis() != rational::Basis::kMonomial) code.let(b(k, 0), code.one(t));
    code.let(b(k, 1), t);
    for (int n = 1; n < top; ++n) {
      std::string next;
      switch (f.basis()) {
        case rational::Basis::kMonomial:
          next = b(k, n) + " * " + t;
          break;
        case rational::Basis::kLegendre:
          next = "(" + code.num(2 * n + 1) + " * " + t + " * " + b(k, n) + " - " + code.num(n) +
                 " * " + b(k, n - 1) + ") / " + code.num(n + 1);
          break;
        case rational::Basis::kChebyshev:
          next = code.num(2) + " * " + t + " * " + b(k, n) + " - " + b(k, n - 1);
          break;
      }
      code.let(b(k, n + 1), next);
    }
  }
  code.comment("the terms, each a product of 1-D polynomials");
  const auto phi = [](int j) { return "phi" + std::to_string(j); };
  code.let(phi(0), code.one(u.front()));
  for (int j = 1; j < basis.size(); ++j)
    code.let(phi(j),
             phi(basis.parent(j)) + " * " + b(basis.factor_coordinate(j), basis.factor_degree(j)));
  code.comment("p / q per channel");
  const auto sum = [&](std::span<const double> coefficients) {
    std::string s;
    for (std::size_t i = 0; i < coefficients.size(); ++i)
      s += (i ? " + " : "") + code.num(coefficients[i]) + " * " + phi(static_cast<int>(i));
    return s;
  };
  for (int c = 0; c < f.channels(); ++c) {
    const std::string n = std::to_string(c);
    code.let("p" + n, sum(f.numerator(c)));
    code.let("q" + n, sum(f.denominator(c)));
    code.let("f" + n, "p" + n + " / q" + n);
  }
}

std::string coordinate_names(const model::RationalModel& r) {
  if (r.parametrization == param::Parametrization::kUnknownInput)
    return std::to_string(r.function.dim_in()) + " UNKNOWN_INPUT coordinates";
  return std::string(param::name(r.parametrization)) + " coordinates";
}

std::string channel_list(int channels) {
  std::string s;
  for (int c = 0; c < channels; ++c) s += (c ? ", f" : "f") + std::to_string(c);
  return s;
}

}  // namespace

std::string rational_cpp(const model::Model& model) {
  const model::RationalModel& r = *model.rational();
  const auto& f = r.function;
  const std::string C = std::to_string(f.channels()), D = std::to_string(f.dim_in());
  Code poly(Language::kCpp), dirs(Language::kCpp);
  std::vector<std::string> u;
  for (int k = 0; k < f.dim_in(); ++k) u.push_back("u[" + std::to_string(k) + "]");
  rational_function(f, u, poly);
  std::vector<std::string> from_directions;
  if (param::is_directional(r.parametrization))
    from_directions = coordinates_from_directions(r.parametrization, dirs);
  std::string out = "// Generated by alta-export-cpp: the model '" + model.expression() +
                    "', a rational function of " + coordinate_names(r) + ", " +
                    channel_count(f.channels()) +
                    ". Self-contained C++17.\n"
                    "//   std::array<double, " +
                    C + "> alta_export::evaluate_coordinates(const double u[" + D + "]);\n";
  if (!from_directions.empty())
    out += "//   std::array<double, " + C +
           "> alta_export::brdf(const double V[3], const double L[3]);\n"
           "// V toward the viewer, L toward the light, in the model's frame (normal +z,\n"
           "// tangent +x); the value is the BRDF, without the cosine factor.\n";
  out +=
      "#pragma once\n\n#include <array>\n#include <cmath>\n\nnamespace alta_export {\n\n"
      "inline double alta_select(bool c, double a, double b) { return c ? a : b; }\n\n"
      "inline std::array<double, " +
      C + "> evaluate_coordinates(const double u[" + D + "]) {\n" + poly.text() + "  return {" +
      channel_list(f.channels()) + "};\n}\n";
  if (!from_directions.empty()) {
    out += "\ninline std::array<double, " + C +
           "> brdf(const double V[3], const double L[3]) {\n"
           "  const double vx = V[0], vy = V[1], vz = V[2], lx = L[0], ly = L[1], lz = L[2];\n" +
           dirs.text() + "  const double u[" + D + "] = {";
    for (std::size_t k = 0; k < from_directions.size(); ++k)
      out += (k ? ", " : "") + from_directions[k];
    out += "};\n  return evaluate_coordinates(u);\n}\n";
  }
  return out + "\n}  // namespace alta_export\n";
}

std::string rational_glsl(const model::Model& model, const GlslOptions& options) {
  const model::RationalModel& r = *model.rational();
  const auto& f = r.function;
  if (f.channels() != 1 && f.channels() != 3)
    throw DataError("the model has " + std::to_string(f.channels()) +
                    " channels: GLSL export needs 1 (luminance) or 3 (RGB)");
  Code code(Language::kGlsl);
  const auto u = param::is_directional(r.parametrization)
                     ? coordinates_from_directions(r.parametrization, code)
                     : std::vector<std::string>{};
  if (u.empty())
    throw DataError("the model is a rational function of " + coordinate_names(r) +
                    ", which a shader cannot compute from L and V; GLSL export takes "
                    "rational functions of " +
                    supported_parametrizations() +
                    " (alta-reparam the data to one before fitting)");
  rational_function(f, u, code);
  std::string shader =
      "// alta-export-glsl: the model '" + model.expression() + "', a rational function of " +
      coordinate_names(r) + ", " + channel_count(f.channels()) +
      ", without the N.L factor.\n"
      "float alta_select(bool c, float a, float b) { return c ? a : b; }\n\n"
      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
      "  float vx = dot(V, X);\n  float vy = dot(V, Y);\n  float vz = dot(V, N);\n"
      "  float lx = dot(L, X);\n  float ly = dot(L, Y);\n  float lz = dot(L, N);\n" +
      code.text() + (f.channels() == 3 ? "  return vec3(f0, f1, f2);\n" : "  return vec3(f0);\n") +
      "}\n";
  if (!options.explorer) return shader;
  // The coefficients are not adjustable: a rational function has no
  // parameter a person would turn.
  return "analytic\n\n::begin parameters\n::end parameters\n\n::begin shader\n" + shader +
         "::end shader\n";
}

std::string rational_matlab(const model::Model& model, const MatlabOptions& options) {
  options.validate();
  const model::RationalModel& r = *model.rational();
  const auto& f = r.function;
  const std::string& name = options.name;
  const std::string C = std::to_string(f.channels()), D = std::to_string(f.dim_in());
  Code code(Language::kMatlab);
  auto u = param::is_directional(r.parametrization)
               ? coordinates_from_directions(r.parametrization, code)
               : std::vector<std::string>{};
  const bool directional = !u.empty();
  std::string out, check;
  if (directional) {
    out = "function rho = " + name + "(V, L)\n% " + name + "  The model '" + model.expression() +
          "', a rational function of\n%   " + coordinate_names(r) +
          ", written by alta-export-matlab.\n%   rho = " + name +
          "(V, L) is the BRDF, without the cosine factor, at N pairs of\n"
          "%   directions: the rows of V (toward the viewer) and L (toward the light),\n"
          "%   N-by-3 matrices in the model's frame (normal +z, tangent +x). rho is\n"
          "%   N-by-" +
          C + ", one column per channel, as libalta's Model::evaluate.\n";
    check =
        "  if ~ismatrix(V) || ~ismatrix(L) || size(V, 2) ~= 3 || size(L, 2) ~= 3 || "
        "size(V, 1) ~= size(L, 1)\n    error('" +
        name +
        ": V and L must be N-by-3 matrices with the same number of rows');\n  end\n"
        "  V = double(V);\n  L = double(L);\n"
        "  vx = V(:, 1);\n  vy = V(:, 2);\n  vz = V(:, 3);\n"
        "  lx = L(:, 1);\n  ly = L(:, 2);\n  lz = L(:, 3);\n";
  } else {
    out = "function rho = " + name + "(U)\n% " + name + "  The model '" + model.expression() +
          "', a rational function of\n%   " + coordinate_names(r) +
          ", written by alta-export-matlab.\n%   rho = " + name +
          "(U) is its value at the N rows of U, an N-by-" + D +
          " matrix of\n%   coordinates; rho is N-by-" + C +
          ", one column per channel, as libalta's Model::evaluate.\n";
    check = "  if ~ismatrix(U) || size(U, 2) ~= " + D + "\n    error('" + name +
            ": U must be an N-by-" + D + " matrix');\n  end\n  U = double(U);\n";
    for (int k = 0; k < f.dim_in(); ++k) u.push_back("U(:, " + std::to_string(k + 1) + ")");
  }
  Code poly(Language::kMatlab);
  rational_function(f, u, poly);
  out += "%   GNU Octave and MATLAB look for this function in the file " + name + ".m.\n" + check +
         code.text() + poly.text() + "  rho = [" + channel_list(f.channels()) + "];\nend\n\n" +
         "function r = alta_select(c, a, b)\n"
         "  % c ? a : b, row by row.\n"
         "  r = b .* ones(size(c));\n"
         "  a = a .* ones(size(c));\n"
         "  r(c) = a(c);\n"
         "end\n";
  return out;
}

}  // namespace alta::exporter
