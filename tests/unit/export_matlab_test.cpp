// The Octave / MATLAB export computes the model libalta evaluates: the tests
// run the exported function files in GNU Octave (one octave-cli process for
// all of them) at a few thousand pairs of directions, grazing and below the
// horizon included, and compare with Model::evaluate to a relative 1e-12.
// Both sides compute in double precision with the same operations, so the
// differences left are those of Octave's x.^2 and x.^3 (products, not
// pow()), a few units in the last place.
//
// Without Octave these tests skip, except in CI (CI set), where they fail:
// CI installs it (scripts/deps.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "alta/error.h"
#include "alta/export/matlab.h"
#include "alta/io/number_format.h"
#include "alta/model/model.h"
#include "rational_models.h"

namespace {

using alta::model::ComponentKind;
using alta::model::Geometry;
using alta::model::Model;
namespace fs = std::filesystem;

constexpr double kTolerance = 1e-12;

// A fresh directory for one test's files, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    std::string t = (fs::temp_directory_path() / "alta-matlab-test.XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path_ = t;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// octave-cli (or octave) on PATH, or "".
std::string find_octave() {
  const char* path = std::getenv("PATH");
  for (const char* exe : {"octave-cli", "octave"}) {
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const fs::path p = fs::path(dir.empty() ? "." : dir) / exe;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  return "";
}

#define OCTAVE_OR_SKIP(octave)                                                            \
  const std::string octave = find_octave();                                               \
  if (octave.empty()) {                                                                   \
    if (std::getenv("CI") && *std::getenv("CI"))                                          \
      GTEST_FAIL() << "octave-cli is not on PATH: CI needs GNU Octave to check the "      \
                      "Octave/MATLAB export (the Debian package octave; scripts/deps.sh " \
                      "installs it)";                                                     \
    GTEST_SKIP() << "octave-cli is not on PATH (apt-get install octave, or "              \
                    "scripts/deps.sh): the exported functions are not run";               \
  }

using Pair = std::array<double, 6>;  // V then L

std::array<double, 3> normalized(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

// Pairs of unit directions (V, L): most above the horizon, many grazing
// (z = 0, or within 1e-9 of it, on either side), some below, and the
// configurations where the geometry has special cases: normal incidence,
// retro-reflection, the mirror configuration (h along the normal), V = -L
// (no half vector) and V, L opposite along the horizon.
std::vector<Pair> test_directions(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto direction = [&](int kind) {  // 0 upper, 1 grazing, 2 lower
    const double x = gauss(rng), y = gauss(rng);
    double z = std::fabs(gauss(rng));
    if (kind == 1) {
      const double r = unit(rng);
      z = r < 0.25 ? 0.0 : (r < 0.5 ? -1e-9 : 1e-9) * unit(rng) * std::hypot(x, y);
    } else if (kind == 2) {
      z = -z;
    }
    return normalized(x, y, z);
  };
  std::vector<Pair> d;
  auto add = [&](const std::array<double, 3>& v, const std::array<double, 3>& l) {
    d.push_back({v[0], v[1], v[2], l[0], l[1], l[2]});
  };
  // Of every 20 pairs: 14 above the horizon, 3 with V, L or both grazing, 3
  // with V, L or both below.
  static const int kinds[20][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
                                   {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
                                   {1, 0}, {0, 1}, {1, 1}, {2, 0}, {0, 2}, {2, 2}};
  for (int i = 0; i < 4000; ++i) {
    const auto v = direction(kinds[i % 20][0]);
    add(v, direction(kinds[i % 20][1]));
  }
  for (int i = 0; i < 50; ++i) {
    const auto l = direction(i % 5 == 0 ? 1 : 0);
    add(l, l);                      // retro-reflection
    add({-l[0], -l[1], l[2]}, l);   // mirror: h = n
    add({-l[0], -l[1], -l[2]}, l);  // V = -L
  }
  add({0, 0, 1}, {0, 0, 1});
  add({1, 0, 0}, {-1, 0, 0});
  add({1, 0, 0}, {1, 0, 0});
  add({0, 1, 0}, {0, 0, 1});
  add(normalized(1e-13, 0, 1), {0, 0, 1});  // h within 1e-13 of n
  return d;
}

// Parameter values away from the components' initial ones (some of which,
// such as disney's metallic or sheen, are 0 and would hide a term), inside
// the bounds, different in each channel.
void set_test_values(Model& m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const std::string& name : m.parameter_names()) {
    alta::model::Parameter& p = m.parameter(name);
    const double initial = p.values[0];
    for (double& v : p.values) {
      if (initial != 0)
        v = initial * (0.7 + 0.6 * u(rng));
      else if (std::isfinite(p.lower) && std::isfinite(p.upper))
        v = p.lower + (p.upper - p.lower) * (0.15 + 0.7 * u(rng));
      else
        v = 0.1 + u(rng);
      v = std::clamp(v, p.lower, p.upper);
    }
  }
  m.relayout();
}

std::string model_expression_for(const alta::model::Component* c) {
  const auto& info = c->info();
  return info.kind == ComponentKind::kLobe ? info.name : "lambert*" + info.name;
}

struct Case {
  std::string what;
  Model model;
  bool expect_nonzero = true;  // most values are neither 0 nor NaN
};

// Every component at test values: as the model lays it out (per-channel
// scale, shared shape), and with every parameter per channel.
std::vector<Case> every_component_cases() {
  std::vector<Case> cases;
  unsigned seed = 10;
  for (const auto* c : alta::model::all_components()) {
    const std::string e = model_expression_for(c);
    Model m = Model::parse(e, 3);
    set_test_values(m, ++seed);
    cases.push_back({e, m});
    for (const auto& name : m.parameter_names()) m.set_shared(name, false);
    set_test_values(m, ++seed);
    cases.push_back({e + " (every parameter per channel)", m});
  }
  return cases;
}

Model with_values(const std::string& expression, int channels,
                  const std::vector<std::pair<std::string, std::vector<double>>>& values) {
  Model m = Model::parse(expression, channels);
  set_test_values(m, 7);
  for (const auto& [name, v] : values) m.parameter(name).values = v;
  m.relayout();
  return m;
}

// The branches that random parameter values do not reach, and values out
// of the bounds, where C++ gives NaN and Octave must not give complex
// numbers.
std::vector<Case> branch_cases() {
  std::vector<Case> c;
  c.push_back(
      {"sgd, shadowing clamped to 0 and exp overflowing",
       with_values("sgd", 3, {{"c", {1e4}}, {"k", {1}}, {"lambda", {0.7}}, {"theta0", {1.2}}})});
  c.push_back(
      {"sgd, lambda = 0 with exp overflowing",
       with_values("sgd", 3, {{"c", {1e4}}, {"k", {1}}, {"lambda", {0}}, {"theta0", {0.2}}})});
  c.push_back({"sgd, negative lambda: shadowing clamped to 1",
               with_values("sgd", 1, {{"c", {3}}, {"k", {1.5}}, {"lambda", {-0.4}}})});
  c.push_back({"disney, roughness below the 0.001 floor, clearcoat a >= 1",
               with_values("disney", 3,
                           {{"roughness", {0.02}},
                            {"clearcoatGloss", {-10}},
                            {"clearcoat", {0.8}},
                            {"anisotropic", {0.9}}})});
  c.push_back({"walter, rough and smooth",
               with_values("lambert*walter + ggx*walter", 2,
                           {{"walter.alpha", {3}}, {"walter_2.alpha", {0.05}}})});
  c.push_back({"lafortune with an integer exponent",
               with_values("lafortune + lafortune-aniso", 3,
                           {{"lafortune.n", {2}}, {"lafortune-aniso.n", {3}}})});
  // Out of the bounds: NaN where C++ takes the square root or a
  // non-integer power of a negative number.
  c.push_back({"fresnel, eta < 1", with_values("lambert*fresnel", 3, {{"eta", {0.5}}}), false});
  c.push_back({"abc, negative B", with_values("abc", 3, {{"B", {-3}}}), false});
  c.push_back({"disney, negative baseColor",
               with_values("disney", 3, {{"baseColor", {-0.5, 0.2, -0.1}}}), false});
  c.push_back({"ashikhmin-shirley-aniso, negative nu",
               with_values("ashikhmin-shirley-aniso", 1, {{"nu", {-3}}}), false});
  return c;
}

// Several terms, per-channel and shared parameters, more components than
// Model::evaluate caches shapes for, a component twice, a factor without
// parameters; 1, 3 and 5 channels.
std::vector<Case> multi_term_cases() {
  std::vector<Case> c;
  {
    Model m = Model::parse(
        "lambert + ggx*schlick*smith-ggx + beckmann*fresnel*v-cavity + ward + blinn*walter + "
        "cook-torrance + beckmann*retro-schlick",
        3);
    m.set_shared("ggx.alpha", false);  // per channel: no shared shape
    m.set_shared("schlick.f0", true);  // shared: evaluated once
    m.set_shared("blinn.ks", true);    // past the shape cache
    m.set_shared("beckmann_2.alpha", false);
    m.parameter("cook-torrance.m").fixed = true;
    m.relayout();
    set_test_values(m, 99);
    c.push_back({m.expression() + " (3 channels)", m});
  }
  {
    Model m = Model::parse("lambert + ggx-aniso*smith-beckmann*schlick + retro-blinn", 1);
    set_test_values(m, 100);
    c.push_back({m.expression() + " (1 channel)", m});
  }
  {
    Model m = Model::parse("lambert + ashikhmin-shirley + disney + sgd*walter", 5);
    m.set_shared("lambert.kd", true);
    m.set_shared("disney.roughness", false);
    set_test_values(m, 101);
    c.push_back({m.expression() + " (5 channels)", m});
  }
  return c;
}

void write_binary(const std::string& path, const std::vector<Pair>& dirs) {
  std::ofstream out(path, std::ios::binary);
  for (const auto& d : dirs) out.write(reinterpret_cast<const char*>(d.data()), sizeof d);
}

std::vector<double> read_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<double> v;
  double x;
  while (in.read(reinterpret_cast<char*>(&x), sizeof x)) v.push_back(x);
  return v;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes each case's export as alta_mK.m, runs them all in one Octave at
// dirs, and returns their values (row-major, N x C), one vector per case.
std::vector<std::vector<double>> run_in_octave(const std::string& octave,
                                               const std::vector<Case>& cases,
                                               const std::vector<Pair>& dirs) {
  ScratchDir dir;
  write_binary(dir / "dirs.bin", dirs);
  std::string names;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    alta::exporter::MatlabOptions options;
    options.name = "alta_m" + std::to_string(i);
    std::ofstream(dir / (options.name + ".m"))
        << alta::exporter::export_matlab(cases[i].model, options);
    names += "'" + options.name + "', ";
  }
  // The driver refuses results that are complex, of another class or shape:
  // a translation must not lean on Octave's automatic conversions.
  std::ofstream(dir / "driver.m")
      << "addpath('" + dir.path() +
             "');\n"
             "fid = fopen('" +
             dir / "dirs.bin" +
             "', 'r');\n"
             "D = fread(fid, [6, Inf], 'double')';\n"
             "fclose(fid);\n"
             "names = {" +
             names +
             "};\n"
             "for i = 1:numel(names)\n"
             "  rho = feval(names{i}, D(:, 1:3), D(:, 4:6));\n"
             "  if ~isreal(rho) || ~isa(rho, 'double') || size(rho, 1) ~= size(D, 1)\n"
             "    fprintf(2, '%s: a complex, non-double or misshapen result\\n', names{i});\n"
             "    exit(3);\n"
             "  end\n"
             "  fid = fopen(['" +
             dir.path() +
             "/', names{i}, '.out'], 'w');\n"
             "  fwrite(fid, rho', 'double');\n"
             "  fclose(fid);\n"
             "end\n";
  // --no-history: Octave 7 reports an error on exit when it cannot save it.
  const std::string log = dir / "octave.log";
  const std::string command = "'" + octave + "' --norc --no-history --quiet --no-window-system '" +
                              dir / "driver.m" + "' > '" + log + "' 2>&1";
  const int rc = std::system(command.c_str());
  EXPECT_EQ(rc, 0) << command << "\n" << read_text(log);
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < cases.size(); ++i)
    out.push_back(read_binary(dir / ("alta_m" + std::to_string(i) + ".out")));
  return out;
}

struct Comparison {
  double worst = 0;  // the largest relative difference
  std::size_t nonzero = 0, nan = 0, values = 0;
};

// Compares got (N x C, row-major) with Model::evaluate at dirs. NaN matches
// NaN only; the relative difference of a and b is |a - b| / max(|a|, |b|).
Comparison compare(const Model& m, const std::vector<Pair>& dirs, const std::vector<double>& got,
                   const std::string& what) {
  Comparison r;
  const auto c = static_cast<std::size_t>(m.channels());
  EXPECT_EQ(got.size(), dirs.size() * c) << what;
  if (got.size() != dirs.size() * c) {
    r.worst = INFINITY;
    return r;
  }
  std::vector<double> want(c);
  int reported = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    m.evaluate(Geometry::from_cartesian(dirs[i].data()), want.data());
    for (std::size_t k = 0; k < c; ++k) {
      const double a = want[k], b = got[i * c + k];
      ++r.values;
      r.nan += std::isnan(a);
      r.nonzero += a != 0 && !std::isnan(a);
      double rel = 0;
      if (std::isnan(a) || std::isnan(b))
        rel = std::isnan(a) && std::isnan(b) ? 0 : INFINITY;
      else if (a != b)
        rel = std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
      if (!(rel <= kTolerance) && reported++ < 3) {
        const auto& d = dirs[i];
        ADD_FAILURE() << what << ": channel " << k << " at V = (" << d[0] << ", " << d[1] << ", "
                      << d[2] << "), L = (" << d[3] << ", " << d[4] << ", " << d[5]
                      << "): Model::evaluate " << a << ", Octave " << b << " (relative " << rel
                      << ")";
      }
      r.worst = std::max(r.worst, rel);
    }
  }
  return r;
}

void check_cases(const std::string& octave, const std::vector<Case>& cases,
                 const std::string& title) {
  const auto dirs = test_directions(2024);
  const auto values = run_in_octave(octave, cases, dirs);
  double worst = 0;
  std::string worst_case = "none";
  std::size_t exact = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Comparison r = compare(cases[i].model, dirs, values[i], cases[i].what);
    exact += r.worst == 0;
    if (r.worst > worst) worst_case = cases[i].what;
    EXPECT_LE(r.worst, kTolerance) << cases[i].what;
    if (cases[i].expect_nonzero) {
      // The case tests something: its guards let most samples through.
      EXPECT_GT(r.nonzero, r.values / 20) << cases[i].what;
      EXPECT_EQ(r.nan, 0u) << cases[i].what;
    } else {
      EXPECT_GT(r.nan, 0u) << cases[i].what << ": no NaN, so nothing out of the bounds";
    }
    worst = std::max(worst, r.worst);
  }
  std::printf(
      "[ figures  ] Octave export, %s: %zu models at %zu direction pairs, %zu of them "
      "to the last bit; max relative difference %g (%s)\n",
      title.c_str(), cases.size(), dirs.size(), exact, worst, worst_case.c_str());
}

TEST(ExportMatlab, EveryComponentAgreesWithModelInOctave) {
  OCTAVE_OR_SKIP(octave);
  std::vector<Case> cases = every_component_cases();
  EXPECT_EQ(cases.size(), 2 * alta::model::all_components().size());
  for (auto& c : branch_cases()) cases.push_back(std::move(c));
  for (auto& c : multi_term_cases()) cases.push_back(std::move(c));
  check_cases(octave, cases, "every component, branches and multi-term models");
}

TEST(ExportMatlab, EveryComponentIsTranslated) {
  const auto all = alta::model::all_components();
  EXPECT_GE(all.size(), 27u);
  for (const auto* c : all) {
    EXPECT_TRUE(alta::exporter::has_matlab_translation(c->info().name)) << c->info().name;
    EXPECT_NO_THROW((void)alta::exporter::export_matlab(Model::parse(model_expression_for(c), 3)))
        << c->info().name;
  }
  EXPECT_FALSE(alta::exporter::has_matlab_translation("no-such-component"));
}

// The lines of a text.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

TEST(ExportMatlab, FunctionFileNamesItselfAndEveryParameterValue) {
  Model m = Model::parse("lambert + beckmann", 3);
  const double third = 1.0 / 3.0, tiny = 2.5e-300, odd = 0.1 + 0x1p-50;
  m.parameter("kd").values = {third, tiny, odd};
  m.parameter("ks").values = {1, 0.5, 20};
  m.parameter("alpha").values = {0.27};
  m.parameter("alpha").fixed = true;
  m.relayout();
  const std::string text = alta::exporter::export_matlab(m);
  const auto lines = lines_of(text);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "function rho = alta_brdf(V, L)");
  EXPECT_EQ(lines[1].rfind("% ALTA_BRDF  The model 'lambert + beckmann' (3 channels)", 0), 0u)
      << lines[1];
  // Every value, exactly: the literal reads back as the double.
  const std::vector<std::pair<std::string, double>> want = {
      {"lambert_kd_0", third}, {"lambert_kd_1", tiny}, {"lambert_kd_2", odd},
      {"beckmann_ks_0", 1},    {"beckmann_ks_2", 20},  {"beckmann_alpha", 0.27}};
  for (const auto& [id, value] : want) {
    bool found = false;
    for (const auto& line : lines) {
      const std::string head = "  " + id + " = ";
      if (line.rfind(head, 0) != 0) continue;
      found = true;
      const std::string literal = line.substr(head.size(), line.find(';') - head.size());
      EXPECT_EQ(std::strtod(literal.c_str(), nullptr), value) << line;
    }
    EXPECT_TRUE(found) << id << " in\n" << text;
  }
  EXPECT_NE(text.find("  beckmann_alpha = 0.27;  % beckmann.alpha (fixed)\n"), std::string::npos);
  EXPECT_NE(text.find("  lambert_kd_0 = 0.3333333333333333;  % lambert.kd[0]\n"),
            std::string::npos);
  EXPECT_NE(text.find("  rho(:, 3) = s;\n"), std::string::npos);
  // Vectorized: the one loop is over the geometry's fields, not the rows.
  for (const auto& line : lines) {
    if (line.find("for ") != std::string::npos && line.find("%") == std::string::npos) {
      EXPECT_EQ(line, "  for f = fieldnames(g)'") << line;
    }
  }

  alta::exporter::MatlabOptions options;
  options.name = "gold_paint";
  const std::string named = alta::exporter::export_matlab(m, options);
  EXPECT_EQ(lines_of(named)[0], "function rho = gold_paint(V, L)");
  EXPECT_NE(named.find("error('gold_paint: V and L must be N-by-3"), std::string::npos);
}

TEST(ExportMatlab, FunctionNameMustBeAnIdentifier) {
  const Model m = Model::parse("lambert", 1);
  const std::vector<std::string> bad_names = {"",
                                              "1brdf",
                                              "my-brdf",
                                              "brdf.m",
                                              "_brdf",
                                              "end",
                                              "function",
                                              "alta_geometry",
                                              "alta_rows",
                                              "alta_lambert",
                                              "alta_cavity",
                                              "alta_v_cavity",
                                              "lambert_kd",
                                              std::string(64, 'a')};
  for (const std::string& bad : bad_names) {
    alta::exporter::MatlabOptions options;
    options.name = bad;
    EXPECT_THROW((void)alta::exporter::export_matlab(m, options), alta::UsageError) << bad;
  }
  const std::vector<std::string> good_names = {"brdf", "B", "gold_2", std::string(63, 'a')};
  for (const std::string& good : good_names) {
    alta::exporter::MatlabOptions options;
    options.name = good;
    EXPECT_NO_THROW(options.validate()) << good;
    EXPECT_NO_THROW((void)alta::exporter::export_matlab(m, options)) << good;
  }
  alta::exporter::MatlabOptions options;
  options.name = "my-brdf";
  try {
    options.validate();
    ADD_FAILURE() << "my-brdf accepted";
  } catch (const alta::UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "the function name 'my-brdf' is not an identifier: a letter, then letters, digits "
              "or '_' (alta_brdf)");
  }
}

TEST(ExportMatlab, NonFiniteValueIsOneDataError) {
  Model m = Model::parse("lambert + blinn", 3);
  m.parameter("blinn.n").values = {INFINITY};
  m.relayout();
  try {
    (void)alta::exporter::export_matlab(m);
    ADD_FAILURE() << "exported";
  } catch (const alta::DataError& e) {
    EXPECT_EQ(std::string(e.what()), "parameter 'blinn.n' is not finite: it cannot be exported");
  }
}

TEST(ExportMatlab, RationalModelsAgreeWithModelInOctave) {
  OCTAVE_OR_SKIP(octave);
  std::vector<Case> cases;
  for (auto& m : alta_test::directional_rational_models())
    cases.push_back(
        {m.expression() + " of " + std::string(alta::param::name(m.rational()->parametrization)),
         m});
  check_cases(octave, cases, "rational functions");
}

TEST(ExportMatlab, RationalModelOfUnknownCoordinatesTakesThem) {
  OCTAVE_OR_SKIP(octave);
  const Model m = alta_test::rational_model(alta::param::Parametrization::kUnknownInput,
                                            alta::rational::Basis::kLegendre, 2, 1, 9);
  ScratchDir dir;
  alta::exporter::MatlabOptions options;
  options.name = "kirby_like";
  const std::string text = alta::exporter::export_matlab(m, options);
  EXPECT_EQ(text.rfind("function rho = kirby_like(U)\n", 0), 0u) << text.substr(0, 80);
  std::ofstream(dir / "kirby_like.m") << text;
  const std::vector<double> u{-0.5, 0.0, 0.7, 1.3, 2.0};
  std::string list;
  for (double x : u) list += alta::io::format_double(x) + "; ";
  const std::string command = "'" + octave + "' --norc --no-history --quiet --eval \"addpath('" +
                              dir.path() + "'); fprintf('%.17g %.17g\\n', kirby_like([" + list +
                              "])');\" > '" + dir / "out.txt" + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir / "out.txt");
  std::istringstream in(read_text(dir / "out.txt"));
  for (double x : u) {
    double want[2], a, b;
    m.evaluate(alta::param::Parametrization::kUnknownInput, 1, &x, 1, want);
    ASSERT_TRUE(in >> a >> b);
    EXPECT_NEAR(a, want[0], 1e-12 * std::fabs(want[0]));
    EXPECT_NEAR(b, want[1], 1e-12 * std::fabs(want[1]));
  }
}

}  // namespace
