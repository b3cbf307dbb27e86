// alta-export-cpp's header: the components' own headers (embedded at build
// time, see CMakeLists.txt) after a shim that stands in for what they
// include, then brdf(), which composes them as Model::evaluate does.
//
// The shim lives in namespace alta_export: its namespace alta_export::std
// is found first by the components' "std::" names, and supplies the few
// names <cmath> does not (clamp, min, max, numbers::pi, numeric_limits), so
// that the header needs nothing beyond <cmath> and <array>, and C++17.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "alta/error.h"
#include "alta/export/export.h"
#include "export/export_rational.h"

namespace alta::model::embedded {
struct SourceFile {
  const char* path;
  const char* text;
};
extern const SourceFile kSourceFiles[];
extern const int kSourceFileCount;
}  // namespace alta::model::embedded

namespace alta::model {

std::string parameter_identifier(const std::string& label, const std::string& name, int channel) {
  std::string s = label + "_" + name;
  if (channel >= 0) s += "_" + std::to_string(channel);
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
  return s;
}

namespace {

constexpr const char* kShim = R"shim(namespace std {
// What the component headers use from outside <cmath>; every other std::
// name they use comes from ::std.
using namespace ::std;
template <class T>
const T& clamp(const T& v, const T& lo, const T& hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}
template <class T>
const T& min(const T& a, const T& b) {
  return b < a ? b : a;
}
template <class T>
const T& max(const T& a, const T& b) {
  return a < b ? b : a;
}
template <class T, decltype(sizeof(0)) N>
T min(const T (&v)[N]) {
  T m = v[0];
  for (decltype(sizeof(0)) i = 1; i < N; ++i)
    if (v[i] < m) m = v[i];
  return m;
}
template <class T>
struct numeric_limits {
  static constexpr T infinity() { return T(HUGE_VAL); }
};
namespace numbers {
inline constexpr double pi = 3.141592653589793238462643383279502884;
}
}  // namespace std

namespace alta::model {
// Stand-ins for component.h: the components' descriptions compile, and are
// never used.
enum class ComponentKind { kLobe, kFactor };
struct ParameterInfo {
  const char* name;
  double initial, lower, upper;
  bool per_channel;
  const char* description;
};
struct ComponentInfo {
  struct NoParameters {};
  template <decltype(sizeof(0)) N>
  ComponentInfo(const char*, ComponentKind, const ParameterInfo (&)[N], const char*,
                bool = false) {}
  ComponentInfo(const char*, ComponentKind, NoParameters, const char*, bool = false) {}
};
template <class Derived>
struct ComponentOf {};
}  // namespace alta::model
)shim";

struct Source {
  std::string path, text;
};

const Source* find_source(const std::string& path) {
  static const std::vector<Source> sources = [] {
    std::vector<Source> v;
    for (int i = 0; i < embedded::kSourceFileCount; ++i)
      v.push_back({embedded::kSourceFiles[i].path, embedded::kSourceFiles[i].text});
    return v;
  }();
  for (const auto& s : sources)
    if (s.path == path || s.path == "libalta/src/" + path || s.path == "libalta/include/" + path)
      return &s;
  return nullptr;
}

// The struct of each component, by component name: found in the embedded
// headers as "struct X : ComponentOf<X>" followed by its name's literal.
struct Definition {
  std::string struct_name;
  std::string path;
};

const std::map<std::string, Definition>& definitions() {
  static const std::map<std::string, Definition> defs = [] {
    std::map<std::string, Definition> m;
    for (int i = 0; i < embedded::kSourceFileCount; ++i) {
      const std::string text = embedded::kSourceFiles[i].text;
      std::size_t at = 0;
      while ((at = text.find("struct ", at)) != std::string::npos) {
        at += 7;
        const std::size_t end = text.find_first_of(" :{", at);
        if (end == std::string::npos) break;
        const std::string name = text.substr(at, end - at);
        const std::string base = " : ComponentOf<" + name + ">";
        if (text.compare(end, base.size(), base) != 0) continue;
        const std::size_t q0 = text.find('"', end);
        const std::size_t q1 = q0 == std::string::npos ? q0 : text.find('"', q0 + 1);
        if (q1 == std::string::npos) continue;
        m[text.substr(q0 + 1, q1 - q0 - 1)] = {name, embedded::kSourceFiles[i].path};
      }
    }
    return m;
  }();
  return defs;
}

// Appends path's text, after the embedded headers it includes, without its
// #include and #pragma lines.
void append_source(const std::string& path, std::set<std::string>& done, std::string& out) {
  const Source* s = find_source(path);
  if (!s) throw Error(ExitCode::kInternal, "internal: no embedded source " + in_quotes(path));
  if (!done.insert(s->path).second) return;
  std::istringstream in(s->text);
  std::string line, body;
  while (std::getline(in, line)) {
    if (line.rfind("#include \"", 0) == 0) {
      const std::string inc = line.substr(10, line.find('"', 10) - 10);
      if (inc != "alta/model/component.h") append_source(inc, done, out);
      continue;
    }
    if (line.rfind("#", 0) == 0) continue;
    body += line + "\n";
  }
  out += "\n// ---- " + s->path + "\n" + body;
}

std::string literal(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw DataError("parameter " + in_quotes(what) + " is not finite: it cannot be exported");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string export_cpp(const Model& model) {
  if (model.rational()) return export_rational_cpp(model);
  const int channels = model.channels();
  std::string out;
  out += "// Generated by alta-export-cpp: the model '" + model.expression() + "' (" +
         std::to_string(channels) +
         (channels == 1 ? " channel" : " channels") +
         "),\n"
         "// with its parameters' values. Self-contained C++17.\n"
         "//   std::array<double, " +
         std::to_string(channels) +
         "> alta_export::brdf(const double V[3], const double L[3]);\n"
         "// V toward the viewer, L toward the light, unit vectors in the model's frame\n"
         "// (normal +z, tangent +x); the value is the BRDF, without the cosine factor.\n"
         "// The components below are libalta's own code.\n"
         "#pragma once\n\n#include <array>\n#include <cmath>\n\nnamespace alta_export {\n\n";
  out += kShim;
  std::set<std::string> done;
  append_source("alta/model/geometry.h", done, out);
  std::string params, body;
  // Per component in model order: its struct and its parameters' names per
  // channel, and whether Model::evaluate scales a shape evaluated once.
  struct Use {
    std::string struct_name;
    std::vector<std::vector<std::string>> names;  // [channel][parameter]
    bool scaled_shape;
  };
  std::vector<std::vector<Use>> uses;
  for (const auto& term : model.terms()) {
    uses.emplace_back();
    for (const auto& inst : term.factors) {
      const auto& info = inst.component->info();
      const auto it = definitions().find(info.name);
      if (it == definitions().end())
        throw Error(ExitCode::kInternal,
                    "internal: no embedded source defines component " + in_quotes(info.name));
      append_source(it->second.path, done, out);
      Use use{it->second.struct_name, std::vector<std::vector<std::string>>(channels), false};
      bool others_shared = !inst.parameters.empty();
      for (std::size_t k = 0; k < inst.parameters.size(); ++k) {
        const Parameter& p = inst.parameters[k];
        if (k > 0) others_shared &= p.shared();
        for (std::size_t v = 0; v < p.values.size(); ++v) {
          const int channel = p.shared() ? -1 : static_cast<int>(v);
          const std::string id = parameter_identifier(inst.label, p.name, channel);
          const std::string what =
              inst.label + "." + p.name + (channel >= 0 ? "[" + std::to_string(v) + "]" : "");
          params += "constexpr double " + id + " = " + literal(p.values[v], what) + ";  // " +
                    what + (p.fixed ? " (fixed)" : "") + "\n";
        }
        for (int c = 0; c < channels; ++c)
          use.names[static_cast<std::size_t>(c)].push_back(
              parameter_identifier(inst.label, p.name, p.shared() ? -1 : c));
      }
      use.scaled_shape = info.scaled_by_first && others_shared;
      uses.back().push_back(std::move(use));
    }
  }
  // brdf() follows Model::evaluate step by step, so that its values agree
  // to the last bit: the same sums and products in the same order.
  const std::string C = std::to_string(channels);
  body += "inline std::array<double, " + C +
          "> brdf(const double V[3], const double L[3]) {\n"
          "  using namespace alta::model;\n"
          "  const double d[6] = {V[0], V[1], V[2], L[0], L[1], L[2]};\n"
          "  const Geometry g = Geometry::from_cartesian(d);\n"
          "  const double* const none = nullptr;\n"
          "  (void)none;\n";
  std::size_t flat = 0;
  for (std::size_t t = 0; t < uses.size(); ++t)
    for (std::size_t f = 0; f < uses[t].size(); ++f, ++flat) {
      const Use& u = uses[t][f];
      if (!(flat < kMaxCachedShapes && u.scaled_shape)) continue;
      std::string list = "1.0";
      for (std::size_t k = 1; k < u.names[0].size(); ++k) list += ", " + u.names[0][k];
      const std::string n = std::to_string(flat);
      body += "  const double p" + n + "[] = {" + list + "};\n  const double shape" + n + " = " +
              u.struct_name + "::evaluate<double>(p" + n + ", g);\n";
    }
  body += "  std::array<double, " + C + "> out{};\n";
  for (int c = 0; c < channels; ++c) {
    body += "  {\n    double sum(0.0);\n";
    flat = 0;
    for (std::size_t t = 0; t < uses.size(); ++t) {
      body += "    {\n      double product(1.0);\n";
      for (std::size_t f = 0; f < uses[t].size(); ++f, ++flat) {
        const Use& u = uses[t][f];
        const auto& names = u.names[static_cast<std::size_t>(c)];
        if (names.empty()) {
          body += "      product *= " + u.struct_name + "::evaluate<double>(none, g);\n";
        } else if (flat < kMaxCachedShapes && u.scaled_shape) {
          body += "      product *= " + names[0] + " * shape" + std::to_string(flat) + ";\n";
        } else {
          std::string list;
          for (std::size_t k = 0; k < names.size(); ++k) list += (k ? ", " : "") + names[k];
          body += "      {\n        const double p[] = {" + list + "};\n        product *= " +
                  u.struct_name + "::evaluate<double>(p, g);\n      }\n";
        }
      }
      body += "      sum += product;\n    }\n";
    }
    body += "    out[" + std::to_string(c) + "] = sum;\n  }\n";
  }
  body += "  return out;\n}\n";
  out += "\n// ---- the model's parameters\n" + params + "\n// ---- the model\n" + body +
         "\n}  // namespace alta_export\n";
  return out;
}

}  // namespace alta::model
