// Code exports compute the model libalta evaluates: the tests compile the
// exported C++ header (with g++) and the GLSL (with glslangValidator, and as
// C++ through a small vec3 shim), run them at random pairs of directions and
// compare with Model::evaluate.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "alta/error.h"
#include "alta/export/cpp.h"
#include "alta/export/glsl.h"
#include "alta/model/model.h"
#include "rational_models.h"

namespace {

using alta::model::Geometry;
using alta::model::Model;

// A fresh temporary directory, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::string t = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                    "/alta-export-test.XXXXXX";
    if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path_ = t;
  }
  ~TempDir() { (void)std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command; its exit status, and its output and errors in *log.
int run(const std::string& command, const TempDir& dir, std::string* log) {
  const std::string out = dir.file("log.txt");
  const int rc = std::system(("(" + command + ") > '" + out + "' 2>&1").c_str());
  *log = read_file(out);
  return rc;
}

// Pairs of unit directions (V, L), mostly above the horizon, some below.
std::vector<std::array<double, 6>> random_directions(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto unit = [&](bool upper) {
    for (;;) {
      double v[3] = {u(rng), u(rng), u(rng)};
      const double r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (r < 0.1 || r > 1.0) continue;
      if (upper) v[2] = std::fabs(v[2]);
      return std::array<double, 3>{v[0] / r, v[1] / r, v[2] / r};
    }
  };
  std::vector<std::array<double, 6>> d;
  for (int i = 0; i < n; ++i) {
    const bool upper = i % 10 != 9;
    const auto v = unit(upper), l = unit(upper);
    d.push_back({v[0], v[1], v[2], l[0], l[1], l[2]});
  }
  // Retro-reflection and normal incidence.
  d.push_back({0.3, 0.4, std::sqrt(0.75), 0.3, 0.4, std::sqrt(0.75)});
  d.push_back({0, 0, 1, 0, 0, 1});
  return d;
}

std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string directions_literal(const std::vector<std::array<double, 6>>& dirs) {
  std::string s = "static const double kDirections[][6] = {\n";
  for (const auto& d : dirs) {
    s += "  {";
    for (int k = 0; k < 6; ++k) s += (k ? ", " : "") + number(d[static_cast<std::size_t>(k)]);
    s += "},\n";
  }
  return s + "};\n";
}

// Reads whitespace-separated numbers.
std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string w;
  while (in >> w) v.push_back(std::strtod(w.c_str(), nullptr));
  return v;
}

// The largest relative difference between the program's values and the
// model's, over every direction and channel.
double max_relative_difference(const Model& m, const std::vector<std::array<double, 6>>& dirs,
                               const std::vector<double>& got) {
  const auto c = static_cast<std::size_t>(m.channels());
  EXPECT_EQ(got.size(), dirs.size() * c);
  if (got.size() != dirs.size() * c) return INFINITY;
  double worst = 0;
  std::vector<double> want(c);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    m.evaluate(Geometry::from_cartesian(dirs[i].data()), want.data());
    for (std::size_t k = 0; k < c; ++k) {
      const double a = want[k], b = got[i * c + k];
      if (a == b) continue;
      const double scale = std::max(std::fabs(a), std::fabs(b));
      const double rel = scale < 1e-300 ? 0.0 : std::fabs(a - b) / scale;
      if (!(rel <= worst)) worst = std::isnan(rel) ? INFINITY : rel;
    }
  }
  return worst;
}

Model rgb_lambert_beckmann() {
  Model m = Model::parse("lambert + beckmann", 3);
  m.parameter("kd").values = {0.11, 0.23, 0.37};
  m.parameter("ks").values = {0.42, 0.55, 0.61};
  m.parameter("alpha").values = {0.27};
  m.relayout();
  return m;
}

Model rgb_ggx_schlick_smith() {
  Model m = Model::parse("lambert + ggx*schlick*smith-ggx", 3);
  m.parameter("kd").values = {0.1, 0.2, 0.3};
  m.parameter("ks").values = {0.5, 0.6, 0.7};
  m.parameter("ggx.alpha").values = {0.21};
  m.parameter("f0").values = {0.04, 0.05, 0.9};
  m.parameter("smith-ggx.alpha").values = {0.33};
  m.relayout();
  return m;
}

Model gray_blinn() {
  Model m = Model::parse("blinn", 1);
  m.parameter("ks").values = {0.8};
  m.parameter("n").values = {37.5};
  m.relayout();
  return m;
}

// --- C++ ---------------------------------------------------------------------

// Compiles the exports of models (each in its own namespace) into one
// program printing brdf() at dirs; the values, one model after another.
std::vector<std::vector<double>> run_cpp_exports(const std::vector<Model>& models,
                                                 const std::vector<std::array<double, 6>>& dirs) {
  TempDir dir;
  std::string main = "#include <cstdio>\n";
  for (std::size_t i = 0; i < models.size(); ++i) {
    const std::string h = "model" + std::to_string(i) + ".h";
    write_file(dir.file(h), alta::exporter::export_cpp(models[i]));
    main += "#define alta_export alta_export_" + std::to_string(i) + "\n#include \"" + h +
            "\"\n#undef alta_export\n";
  }
  main += directions_literal(dirs);
  main += "int main() {\n";
  for (std::size_t i = 0; i < models.size(); ++i)
    main += "  for (const auto& d : kDirections) {\n    const auto v = alta_export_" +
            std::to_string(i) +
            "::brdf(d, d + 3);\n    for (double x : v) std::printf(\"%.17g \", x);\n  }\n"
            "  std::printf(\"\\n\");\n";
  main += "  return 0;\n}\n";
  write_file(dir.file("main.cpp"), main);
  std::string log;
  const int rc =
      run("cd '" + dir.file("") + "' && g++ -std=c++17 -Wall -Wextra -Werror -pedantic " +
              "-O1 -o prog main.cpp && ./prog > values.txt",
          dir, &log);
  EXPECT_EQ(rc, 0) << log;
  std::vector<std::vector<double>> out;
  std::istringstream lines(read_file(dir.file("values.txt")));
  std::string line;
  while (std::getline(lines, line)) out.push_back(numbers_of(line));
  out.resize(models.size());
  return out;
}

TEST(ExportCpp, HeaderIsSelfContainedAndNamesEveryParameter) {
  const std::string h = alta::exporter::export_cpp(rgb_lambert_beckmann());
  EXPECT_NE(h.find("namespace alta_export"), std::string::npos);
  EXPECT_NE(h.find("std::array<double, 3> brdf(const double V[3], const double L[3])"),
            std::string::npos);
  for (const char* name : {"lambert_kd_0", "lambert_kd_1", "lambert_kd_2", "beckmann_ks_0",
                           "beckmann_ks_2", "beckmann_alpha"})
    EXPECT_NE(h.find("constexpr double " + std::string(name) + " = "), std::string::npos) << name;
  EXPECT_NE(h.find("// beckmann.ks[1]"), std::string::npos);
  std::istringstream in(h);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#include", 0) == 0) {
      EXPECT_TRUE(line == "#include <array>" || line == "#include <cmath>") << line;
    }
  }
}

TEST(ExportCpp, CompiledHeaderAgreesWithModel) {
  const std::vector<Model> models = {rgb_lambert_beckmann(), rgb_ggx_schlick_smith(), gray_blinn()};
  const auto dirs = random_directions(200, 1);
  const auto values = run_cpp_exports(models, dirs);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double d = max_relative_difference(models[i], dirs, values[i]);
    EXPECT_LE(d, 1e-12) << models[i].expression();
    std::printf("[ figures  ] C++ export of '%s': max relative difference %g\n",
                models[i].expression().c_str(), d);
  }
}

// Every registered component, alone (lobes) or on a lambert lobe (factors),
// at its initial parameter values.
std::vector<Model> every_component_models() {
  std::vector<Model> models;
  for (const auto* c : alta::model::all_components()) {
    const auto& info = c->info();
    const std::string e =
        info.kind == alta::model::ComponentKind::kLobe ? info.name : "lambert*" + info.name;
    models.push_back(Model::parse(e, 3));
  }
  return models;
}

TEST(ExportCpp, EveryComponentAgreesWithModel) {
  const auto models = every_component_models();
  const auto dirs = random_directions(200, 2);
  const auto values = run_cpp_exports(models, dirs);
  double worst = 0;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double d = max_relative_difference(models[i], dirs, values[i]);
    EXPECT_LE(d, 1e-12) << models[i].expression();
    worst = std::max(worst, d);
  }
  std::printf("[ figures  ] C++ export, %zu components: max relative difference %g\n",
              models.size(), worst);
}

// --- GLSL --------------------------------------------------------------------

// GLSL's vocabulary in C++ (double precision): enough for the exports.
constexpr const char* kGlslShim = R"(#include <cmath>
#include <cstdio>
namespace glsl {
struct vec3 {
  double x, y, z;
  vec3() : x(0), y(0), z(0) {}
  explicit vec3(double a) : x(a), y(a), z(a) {}
  vec3(double a, double b, double c) : x(a), y(b), z(c) {}
};
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 operator/(vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double length(vec3 a) { return std::sqrt(dot(a, a)); }
inline vec3 normalize(vec3 a) { return a / length(a); }
inline double min(double a, double b) { return b < a ? b : a; }
inline double max(double a, double b) { return a < b ? b : a; }
inline double clamp(double v, double lo, double hi) { return min(max(v, lo), hi); }
inline double pow(double a, double b) { return std::pow(a, b); }
inline double exp(double a) { return std::exp(a); }
inline double log(double a) { return std::log(a); }
inline double sqrt(double a) { return std::sqrt(a); }
inline double acos(double a) { return std::acos(a); }
inline double abs(double a) { return std::fabs(a); }
inline double atan(double y, double x) { return std::atan2(y, x); }
}  // namespace glsl
#define float double
)";

// Evaluates GLSL texts (each defining BRDF, with `uniforms` given values
// before it) as C++ at dirs, seen in a frame N, X, Y: turned (by 30 degrees
// about z then 20 about x), or the model's own (whose dot products are then
// exact, so that the geometry is Geometry's to the bit and every guard of a
// component meets the same numbers as libalta's).
std::vector<std::vector<double>> run_glsl_as_cpp(const std::vector<std::string>& shaders,
                                                 const std::vector<std::string>& uniforms,
                                                 const std::vector<std::array<double, 6>>& dirs,
                                                 bool turned = true) {
  TempDir dir;
  std::string main = kGlslShim;
  for (std::size_t i = 0; i < shaders.size(); ++i)
    main += "namespace glsl {\nnamespace m" + std::to_string(i) + " {\n" + uniforms[i] +
            shaders[i] + "}\n}\n";
  main += "#undef float\n" + directions_literal(dirs);
  main += std::string("int main() {\n  using glsl::vec3;\n  const bool turned = ") +
          (turned ? "true" : "false") + ";\n";
  main +=
      R"(  const double a = turned ? 0.5235987755982988 : 0.0, b = turned ? 0.3490658503988659 : 0.0;
  const vec3 X(std::cos(a), std::sin(a), 0.0);
  const vec3 Y(-std::sin(a) * std::cos(b), std::cos(a) * std::cos(b), std::sin(b));
  const vec3 N(std::sin(a) * std::sin(b), -std::cos(a) * std::sin(b), std::cos(b));
  auto world = [&](const double* d) { return X * d[0] + Y * d[1] + N * d[2]; };
)";
  for (std::size_t i = 0; i < shaders.size(); ++i)
    main += "  for (const auto& d : kDirections) {\n    const vec3 v = glsl::m" +
            std::to_string(i) +
            "::BRDF(world(d + 3), world(d), N, X, Y);\n"
            "    std::printf(\"%.17g %.17g %.17g \", v.x, v.y, v.z);\n  }\n"
            "  std::printf(\"\\n\");\n";
  main += "  return 0;\n}\n";
  write_file(dir.file("main.cpp"), main);
  std::string log;
  const int rc =
      run("cd '" + dir.file("") + "' && g++ -std=c++17 -w -O1 -o prog main.cpp && ./prog > v.txt",
          dir, &log);
  EXPECT_EQ(rc, 0) << log;
  std::vector<std::vector<double>> out;
  std::istringstream lines(read_file(dir.file("v.txt")));
  std::string line;
  while (std::getline(lines, line)) out.push_back(numbers_of(line));
  out.resize(shaders.size());
  return out;
}

// The cases the components guard against, in the model's frame, exactly:
// grazing and below-horizon directions, H undefined (V = -L), H = N
// (mirror directions: hx^2 + hy^2 = 0), Schlick's back vector undefined
// (V = (L.x, L.y, -L.z)) or below the horizon, and cosines a rounding past 1.
std::vector<std::array<double, 6>> degenerate_directions() {
  const double z = std::sqrt(1.0 - 1e-12);
  return {
      {0, 0, 1, 0, 0, 1},
      {0.36, 0.48, 0.8, 0.36, 0.48, 0.8},                    // retro-reflection: K = N
      {-0.36, -0.48, 0.8, 0.36, 0.48, 0.8},                  // mirror: H = N
      {-0.6, 0, 0.8, 0.6, 0, 0.8},                           // mirror along x
      {0.36, 0.48, 0.8, -0.36, -0.48, -0.8},                 // V = -L
      {0.6, 0.8, 0, -0.6, -0.8, 0},                          // V = -L, both grazing
      {1, 0, 0, 0.36, 0.48, 0.8},                            // V grazing
      {0.36, 0.48, 0.8, 0, 1, 0},                            // L grazing
      {0, 1, 0, 0, 1, 0},                                    // both grazing, V = L: K undefined
      {0.36, 0.48, -0.8, 0.36, 0.48, 0.8},                   // K undefined
      {0, 0.6, -0.8, 0.8, 0, 0.6},                           // K below the horizon
      {0.36, 0.48, -0.8, -0.6, 0, -0.8},                     // both below
      {z, 0, 1e-6, 0.36, 0.48, 0.8},                         // V a millionth above grazing
      {0.36, 0.48, 0.8, 0, -z, 1e-6},                        // L a millionth above grazing
      {0, 0, 1.0000000000000002, 0, 0, 1.0000000000000002},  // cosines past 1
  };
}

// The values of a 1-channel model's vec3 results: their first components
// (after checking the three are equal).
std::vector<double> channels_of(const Model& m, const std::vector<double>& rgb) {
  if (m.channels() == 3) return rgb;
  std::vector<double> v;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    EXPECT_EQ(rgb[i], rgb[i + 1]);
    EXPECT_EQ(rgb[i], rgb[i + 2]);
    v.push_back(rgb[i]);
  }
  return v;
}

// Runs glslangValidator on a fragment shader calling BRDF.
void expect_valid_glsl(const std::string& prelude, const std::string& shader,
                       const std::string& what) {
  TempDir dir;
  write_file(
      dir.file("brdf.frag"),
      "#version 330\n" + prelude + shader +
          "out vec4 color;\nvoid main() {\n  vec3 n = vec3(0.0, 0.0, 1.0);\n"
          "  vec3 l = normalize(vec3(0.3, 0.2, 0.9));\n"
          "  vec3 v = normalize(vec3(-0.3, 0.1, 0.8));\n"
          "  color = vec4(BRDF(l, v, n, vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0)), 1.0);\n}\n");
  std::string log;
  const int rc = run("glslangValidator '" + dir.file("brdf.frag") + "'", dir, &log);
  EXPECT_EQ(rc, 0) << what << ":\n" << log << "\n" << read_file(dir.file("brdf.frag"));
}

// The parts of a BRDF Explorer file: its parameter lines and its shader.
struct ExplorerFile {
  std::vector<std::vector<std::string>> parameters;
  std::string shader;
};

ExplorerFile parse_explorer(const std::string& text) {
  ExplorerFile f;
  std::istringstream in(text);
  std::string line;
  EXPECT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "analytic");
  enum { kNone, kParameters, kShader } where = kNone;
  int blocks = 0;
  while (std::getline(in, line)) {
    if (line == "::begin parameters") {
      EXPECT_EQ(where, kNone);
      where = kParameters;
    } else if (line == "::end parameters") {
      EXPECT_EQ(where, kParameters);
      where = kNone;
      ++blocks;
    } else if (line == "::begin shader") {
      EXPECT_EQ(where, kNone);
      where = kShader;
    } else if (line == "::end shader") {
      EXPECT_EQ(where, kShader);
      where = kNone;
      ++blocks;
    } else if (where == kParameters) {
      std::istringstream w(line);
      std::vector<std::string> words;
      std::string word;
      while (w >> word) words.push_back(word);
      f.parameters.push_back(words);
    } else if (where == kShader) {
      EXPECT_NE(line.rfind("#", 0), 0u) << "a line starting with # in the shader: " << line;
      f.shader += line + "\n";
    } else {
      EXPECT_TRUE(line.empty()) << line;
    }
  }
  EXPECT_EQ(blocks, 2);
  return f;
}

// Every number in a GLSL text, outside comments, is a float literal (has a
// point): 1.0, 2.5e-3, never 1.
void expect_float_literals_only(const std::string& text) {
  std::string s;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) s += line.substr(0, line.find("//")) + "\n";
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (ident(s[i]) && !std::isdigit(static_cast<unsigned char>(s[i]))) {
      while (i < s.size() && ident(s[i])) ++i;  // an identifier, digits and all
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) continue;
    std::size_t j = i;
    bool point = false;
    while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.'))
      point |= s[j++] == '.';
    EXPECT_TRUE(point) << "integer literal at: " << s.substr(i > 20 ? i - 20 : 0, 40);
    if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
      ++j;
      if (j < s.size() && (s[j] == '-' || s[j] == '+')) ++j;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    }
    i = j;
  }
}

// A shader to run as C++, with the values of its uniforms.
struct GlslProgram {
  std::string shader, uniforms;
};

// Exports a model as the plain function or as a BRDF Explorer file,
// checking on the way what either form promises (valid GLSL, float
// literals only; for the file, one adjustable parameter per free value,
// within its range, and no '#' line).
GlslProgram checked_glsl(const Model& m, bool explorer) {
  if (!explorer) {
    const std::string shader = alta::exporter::export_glsl(m);
    expect_float_literals_only(shader);
    expect_valid_glsl("", shader, m.expression());
    return {shader, ""};
  }
  const ExplorerFile f = parse_explorer(alta::exporter::export_glsl(m, {true}));
  EXPECT_EQ(f.parameters.size(), static_cast<std::size_t>(m.free_count())) << m.expression();
  std::string decl, values;
  for (const auto& p : f.parameters) {
    EXPECT_EQ(p.size(), 5u);
    if (p.size() != 5) continue;
    EXPECT_EQ(p[0], "float");
    const double lo = std::stod(p[2]), hi = std::stod(p[3]), def = std::stod(p[4]);
    EXPECT_TRUE(std::isfinite(lo) && std::isfinite(hi) && lo <= def && def <= hi) << p[1];
    for (const std::string& n : {p[2], p[3], p[4]}) EXPECT_NE(n.find('.'), std::string::npos) << n;
    decl += "uniform float " + p[1] + ";\n";
    values += "const double " + p[1] + " = " + p[4] + ";\n";
  }
  // Every free parameter value, by its name.
  for (const std::string& name : m.free_names()) {
    std::string id = name;
    for (char& c : id)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    if (id.back() == '_') id.pop_back();
    bool found = false;
    for (const auto& p : f.parameters) found |= p.size() == 5 && p[1] == id;
    EXPECT_TRUE(found) << name << " (" << id << ")";
  }
  expect_float_literals_only(f.shader);
  expect_valid_glsl(decl, f.shader, m.expression() + " --explorer");
  return {f.shader, values};
}

// Each model's largest relative difference from Model::evaluate, as GLSL
// run as C++: at random directions in a turned frame, and at the
// degenerate ones in the model's frame.
std::vector<double> glsl_differences(const std::vector<Model>& models, bool explorer,
                                     unsigned seed) {
  std::vector<std::string> shaders, uniforms;
  for (const auto& m : models) {
    const GlslProgram p = checked_glsl(m, explorer);
    shaders.push_back(p.shader);
    uniforms.push_back(p.uniforms);
  }
  const auto dirs = random_directions(200, seed);
  const auto edges = degenerate_directions();
  const auto values = run_glsl_as_cpp(shaders, uniforms, dirs);
  const auto edge_values = run_glsl_as_cpp(shaders, uniforms, edges, false);
  std::vector<double> d;
  for (std::size_t i = 0; i < models.size(); ++i)
    d.push_back(std::max(
        max_relative_difference(models[i], dirs, channels_of(models[i], values[i])),
        max_relative_difference(models[i], edges, channels_of(models[i], edge_values[i]))));
  return d;
}

// The bound of every comparison: the translations compute what the C++
// does, in the same order, but smith-beckmann's erf is an approximation
// (1.2e-7 relative), squared by its two G1 factors.
constexpr double kGlslBound = 1e-6;

// Checks each model's difference against the bound, and prints it.
void expect_glsl_agrees(const std::vector<Model>& models, bool explorer, unsigned seed,
                        const char* what) {
  const auto d = glsl_differences(models, explorer, seed);
  for (std::size_t i = 0; i < models.size(); ++i) {
    EXPECT_LE(d[i], kGlslBound) << models[i].expression() << (explorer ? " --explorer" : "");
    std::printf("[ figures  ] %s%s of '%s' (as C++): max relative difference %g\n", what,
                explorer ? ", BRDF Explorer shader" : "", models[i].expression().c_str(), d[i]);
  }
}

// Every registered component, plus models that reach the parts the
// initial values leave at 0 or 1: disney's metallic, subsurface, sheen and
// clearcoat lobes and anisotropy; its roughness clamp; sgd's shadowing, in
// its clamps and past exp's overflow for lambda > 0 and lambda = 0.
std::vector<Model> every_component_and_branch_models() {
  std::vector<Model> models = every_component_models();
  {
    Model m = Model::parse("disney", 3);
    m.parameter("baseColor").values = {0.8, 0.5, 0.2};
    m.parameter("metallic").values = {0.3};
    m.parameter("subsurface").values = {0.4};
    m.parameter("specular").values = {0.6};
    m.parameter("roughness").values = {0.35};
    m.parameter("anisotropic").values = {0.6};
    m.parameter("sheen").values = {0.7};
    m.parameter("clearcoat").values = {0.8};
    m.parameter("clearcoatGloss").values = {0.4};
    m.relayout();
    models.push_back(std::move(m));
  }
  {
    Model m = Model::parse("disney", 1);
    m.parameter("roughness").values = {0.02};  // alpha 4e-4: both clamped to 0.001
    m.parameter("clearcoat").values = {1.0};
    m.parameter("clearcoatGloss").values = {0.0};
    m.relayout();
    models.push_back(std::move(m));
  }
  {
    Model m = Model::parse("sgd", 3);
    m.parameter("rhoS").values = {0.2, 0.3, 0.4};
    m.parameter("alpha").values = {0.1};
    m.parameter("p").values = {0.8};
    m.parameter("kap").values = {30.0};
    m.parameter("f0").values = {0.1};
    m.parameter("f1").values = {-0.2};
    m.parameter("c").values = {2.0};  // G1 from 1 down to its clamp at 0
    m.parameter("k").values = {2.0};
    m.relayout();
    models.push_back(std::move(m));
  }
  for (const double lambda : {2.0, 0.0}) {
    Model m = Model::parse("sgd", 1);
    m.parameter("lambda").values = {lambda};
    // e = 1000 (theta - 0.5): past 88 beyond 0.588 rad, past 700 beyond 1.2.
    m.parameter("c").values = {1000.0};
    m.parameter("k").values = {1.0};
    m.parameter("theta0").values = {0.5};
    m.relayout();
    models.push_back(std::move(m));
  }
  {
    Model m = Model::parse("ashikhmin-shirley-aniso", 3);
    m.parameter("nu").values = {5.0};
    m.parameter("nv").values = {80.0};
    m.relayout();
    models.push_back(std::move(m));
  }
  return models;
}

TEST(ExportGlsl, EveryRegisteredComponentHasATranslation) {
  for (const auto* c : alta::model::all_components())
    EXPECT_TRUE(alta::exporter::has_glsl_translation(c->info().name)) << c->info().name;
  EXPECT_FALSE(alta::exporter::has_glsl_translation("no-such-component"));
}

TEST(ExportGlsl, ValidatesAndAgreesWithModel) {
  expect_glsl_agrees({rgb_lambert_beckmann(), rgb_ggx_schlick_smith(), gray_blinn()}, false, 3,
                     "GLSL export");
}

TEST(ExportGlsl, EveryComponentValidatesAndAgrees) {
  expect_glsl_agrees(every_component_and_branch_models(), false, 4, "GLSL export");
}

TEST(ExportGlsl, EveryComponentExplorerFileCompilesAndAgrees) {
  expect_glsl_agrees(every_component_and_branch_models(), true, 6, "GLSL export");
}

// Terms mixing the components translated last with per-channel, shared
// (some made so against their default) and fixed parameters, and a
// component used twice.
std::vector<Model> mixed_models() {
  std::vector<Model> models;
  {
    Model m = Model::parse("disney + retro-blinn*retro-schlick + ashikhmin-shirley*smith-ggx", 3);
    m.parameter("baseColor").values = {0.7, 0.45, 0.25};
    m.parameter("metallic").values = {0.2};
    m.parameter("metallic").fixed = true;
    m.parameter("sheen").values = {0.5};
    m.parameter("clearcoat").values = {0.3};
    m.parameter("retro-blinn.ks").values = {0.05, 0.07, 0.09};
    m.relayout();
    m.set_shared("retro-blinn.n", false);
    m.parameter("retro-blinn.n").values = {8.0, 12.0, 15.0};
    m.set_shared("retro-schlick.f0", true);
    m.parameter("retro-schlick.f0").values = {0.3};
    m.parameter("ashikhmin-shirley.ks").values = {0.3, 0.2, 0.1};
    m.parameter("ashikhmin-shirley.n").values = {60.0};
    m.parameter("smith-ggx.alpha").values = {0.2};
    m.relayout();
    models.push_back(std::move(m));
  }
  {
    Model m =
        Model::parse("lambert + sgd + retro-beckmann*schlick + ashikhmin-shirley-aniso*fresnel", 3);
    m.parameter("kd").values = {0.1, 0.08, 0.05};
    m.parameter("rhoS").values = {0.2, 0.3, 0.4};
    m.relayout();
    m.set_shared("sgd.alpha", false);
    m.parameter("sgd.alpha").values = {0.04, 0.05, 0.07};
    m.parameter("sgd.c").values = {0.5};
    m.parameter("sgd.k").values = {3.0};
    m.parameter("retro-beckmann.alpha").values = {0.4};
    m.parameter("schlick.f0").values = {0.2, 0.5, 0.9};
    m.parameter("nu").values = {10.0};
    m.parameter("nv").values = {40.0};
    m.parameter("nv").fixed = true;
    m.relayout();
    models.push_back(std::move(m));
  }
  {
    Model m = Model::parse("retro-beckmann + retro-beckmann*retro-schlick + disney", 1);
    m.parameter("retro-beckmann.alpha").values = {0.2};
    m.parameter("retro-beckmann_2.alpha").values = {0.6};
    m.parameter("retro-beckmann_2.ks").values = {0.3};
    m.parameter("anisotropic").values = {0.8};
    m.relayout();
    models.push_back(std::move(m));
  }
  return models;
}

TEST(ExportGlsl, MixedModelsValidateAndAgree) {
  expect_glsl_agrees(mixed_models(), false, 7, "GLSL export");
  expect_glsl_agrees(mixed_models(), true, 8, "GLSL export");
}

TEST(ExportGlsl, ExplorerFileHasEveryFreeParameterAndCompiles) {
  expect_glsl_agrees({rgb_lambert_beckmann(), rgb_ggx_schlick_smith(), gray_blinn()}, true, 5,
                     "GLSL export");
}

// A component outside the registry, as a program linking libalta can put
// in a model (Model::from_terms): the export names it.
struct UnregisteredLobe : alta::model::ComponentOf<UnregisteredLobe> {
  static const alta::model::ComponentInfo& info_of() {
    static const alta::model::ComponentInfo info{"unregistered-lobe",
                                                 alta::model::ComponentKind::kLobe,
                                                 {{"ks", 0.5, 0.0, 1.0, true, "scale"}},
                                                 "ks"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry&) {
    return p[0];
  }
};

TEST(ExportGlsl, ComponentOutsideTheRegistryIsOneDataError) {
  static const UnregisteredLobe lobe;
  alta::model::Parameter ks;
  ks.name = "ks";
  ks.values = {0.5};
  alta::model::ComponentInstance inst;
  inst.component = &lobe;
  inst.parameters = {ks};
  alta::model::Term term;
  term.factors = {inst};
  const Model m = Model::from_terms({term}, 3);
  try {
    (void)alta::exporter::export_glsl(m);
    ADD_FAILURE() << "exported";
  } catch (const alta::DataError& err) {
    EXPECT_EQ(std::string(err.what()), "component 'unregistered-lobe' has no GLSL translation");
  }
}

// --- rational models -----------------------------------------------------------

TEST(ExportCpp, RationalModelsAgreeWithModel) {
  const auto models = alta_test::directional_rational_models();
  const auto dirs = random_directions(300, 11);
  const auto edges = degenerate_directions();
  auto all = dirs;
  all.insert(all.end(), edges.begin(), edges.end());
  const auto values = run_cpp_exports(models, all);
  for (std::size_t i = 0; i < models.size(); ++i) {
    const double d = max_relative_difference(models[i], all, values[i]);
    EXPECT_LE(d, 1e-12) << models[i].expression() << " of "
                        << alta::param::name(models[i].rational()->parametrization);
    std::printf("[ figures  ] C++ export of %s of %s: max relative difference %g\n",
                models[i].expression().c_str(),
                std::string(alta::param::name(models[i].rational()->parametrization)).c_str(), d);
  }
}

TEST(ExportCpp, RationalModelOfUnknownCoordinatesEvaluatesThem) {
  const Model m = alta_test::rational_model(alta::param::Parametrization::kUnknownInput,
                                            alta::rational::Basis::kChebyshev, 2, 2, 5);
  TempDir dir;
  write_file(dir.file("m.h"), alta::exporter::export_cpp(m));
  const std::vector<std::array<double, 2>> points{{0.1, 0.2}, {-0.4, 1.9}, {2.5, -1.0}};
  std::string main = "#include <cstdio>\n#include \"m.h\"\nint main() {\n";
  for (const auto& u : points)
    main +=
        "  { const double u[2] = {" + number(u[0]) + ", " + number(u[1]) +
        "}; for (double x : alta_export::evaluate_coordinates(u)) std::printf(\"%.17g \", x); }\n";
  write_file(dir.file("main.cpp"), main + "  return 0;\n}\n");
  std::string log;
  ASSERT_EQ(run("cd '" + dir.file("") + "' && g++ -std=c++17 -Wall -Wextra -Werror -pedantic -O1 " +
                    "-o prog main.cpp && ./prog > v.txt",
                dir, &log),
            0)
      << log;
  const auto got = numbers_of(read_file(dir.file("v.txt")));
  ASSERT_EQ(got.size(), 6u);
  EXPECT_EQ(alta::exporter::export_cpp(m).find("brdf("), std::string::npos)
      << "no directions to take for UNKNOWN_INPUT";
  for (std::size_t i = 0; i < points.size(); ++i) {
    double want[2];
    m.evaluate(alta::param::Parametrization::kUnknownInput, 2, points[i].data(), 1, want);
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(got[2 * i + c], want[c], 1e-12 * std::fabs(want[c]));
  }
}

TEST(ExportGlsl, RationalModelsValidateAndAgree) {
  expect_glsl_agrees(alta_test::directional_rational_models(), false, 12, "rational");
}

TEST(ExportGlsl, RationalModelExplorerFileHasNoParametersAndCompiles) {
  const auto models = alta_test::directional_rational_models();
  expect_glsl_agrees({models.front(), models.back()}, true, 13, "rational");
}

TEST(ExportGlsl, RationalModelOfUnknownCoordinatesIsOneDataError) {
  const Model m = alta_test::rational_model(alta::param::Parametrization::kUnknownInput,
                                            alta::rational::Basis::kMonomial, 1, 1, 3);
  try {
    alta::exporter::export_glsl(m);
    ADD_FAILURE() << "no error";
  } catch (const alta::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("1 UNKNOWN_INPUT coordinates, which a shader cannot "
                                         "compute from L and V"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
