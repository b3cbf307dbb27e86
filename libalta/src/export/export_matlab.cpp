// alta-export-matlab's function file: each component translated by hand
// into an Octave / MATLAB function of its parameters and of the geometry of
// N samples at once (column vectors, the quantities Geometry::from_cartesian
// computes, computed the same way), and a main function that composes them
// per channel as Model::evaluate does.
//
// Both sides compute in double precision, so the translations keep the
// components' operations in their order (the same products, quotients and
// recip()s, left to right), and the tests ask for agreement to 1e-12.
// Vectorizing needs care where C++ branches per sample: a component's
// guard selects the rows it computes (alta_rows), so that no value is
// computed where the C++ code returns early, and no row turns complex: .^,
// sqrt, acos and log of a negative number give complex numbers in Octave
// where C++ gives NaN; the helpers alta_pow and alta_sqrt give C++'s NaN
// for bases that depend on parameters, and the geometry's bases are
// positive inside the guards.
#include <cmath>
#include <map>
#include <set>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "alta/export/export.h"
#include "export/export_rational.h"

namespace alta::model {

namespace {

struct MatlabTranslation {
  std::vector<std::string> needs;  // helpers it calls, from matlab_helpers()
  std::string body;                // statements setting r, N-by-1; parameters named as in the header
};

// Helpers, in an order where each only calls earlier ones (MATLAB does not
// care about the order; a reader does).
const std::vector<std::pair<std::string, std::string>>& matlab_helpers() {
  static const std::vector<std::pair<std::string, std::string>> h = {
      {"alta_rows",
       "function s = alta_rows(g, ok)\n"
       "  % The samples ok of the geometry g.\n"
       "  s = struct();\n"
       "  for f = fieldnames(g)'\n"
       "    s.(f{1}) = g.(f{1})(ok);\n"
       "  end\n"
       "end\n"},
      {"alta_pow",
       "function y = alta_pow(b, e)\n"
       "  % std::pow: NaN for a negative base and a non-integer exponent, where\n"
       "  % .^ would turn every element complex.\n"
       "  bad = b < 0 & e ~= fix(e);\n"
       "  if any(bad(:))\n"
       "    y = abs(b) .^ e;\n"
       "    odd = b < 0 & mod(e, 2) == 1;\n"
       "    y(odd) = -y(odd);\n"
       "    y(bad) = NaN;\n"
       "  else\n"
       "    y = b .^ e;\n"
       "  end\n"
       "end\n"},
      {"alta_sqrt",
       "function y = alta_sqrt(x)\n"
       "  % std::sqrt: NaN for a negative x, where sqrt would give a complex number.\n"
       "  y = NaN(size(x));\n"
       "  ok = x >= 0;\n"
       "  y(ok) = sqrt(x(ok));\n"
       "end\n"},
      {"alta_clamp01",
       "function y = alta_clamp01(x)\n"
       "  % std::clamp(x, 0, 1), which keeps NaN.\n"
       "  y = x;\n"
       "  y(y < 0) = 0;\n"
       "  y(y > 1) = 1;\n"
       "end\n"},
      {"alta_schlick_weight",
       "function w = alta_schlick_weight(c)\n"
       "  % (1 - c)^5, clamped to [0, 1].\n"
       "  m = alta_clamp01(1 - c);\n"
       "  m2 = m .* m;\n"
       "  w = m2 .* m2 .* m;\n"
       "end\n"},
      {"alta_fresnel_dielectric",
       "function F = alta_fresnel_dielectric(eta, c)\n"
       "  % The unpolarized Fresnel reflectance of a dielectric, for the cosine c.\n"
       "  g = alta_sqrt(eta .* eta + (c .* c - 1));\n"
       "  gmc = g - c;\n"
       "  gpc = g + c;\n"
       "  r = (c .* gpc - 1) .* (1 ./ (c .* gmc + 1));\n"
       "  F = 0.5 .* (gmc .* gmc) .* (1 ./ (gpc .* gpc)) .* (1 + r .* r);\n"
       "end\n"},
      {"alta_tan2_h",
       "function t2 = alta_tan2_h(g)\n"
       "  % tan^2 th_h from the half vector's components: no cancellation near the normal.\n"
       "  t2 = (g.Hx .* g.Hx + g.Hy .* g.Hy) ./ (g.Hz .* g.Hz);\n"
       "end\n"},
      {"alta_tan_of_cos",
       "function t = alta_tan_of_cos(c)\n"
       "  % 0 within rounding of the normal.\n"
       "  s2 = 1 - c .* c;\n"
       "  t = zeros(size(c));\n"
       "  ok = s2 > 0;\n"
       "  t(ok) = sqrt(s2(ok)) ./ c(ok);\n"
       "end\n"},
      {"alta_cavity",
       "function G = alta_cavity(g)\n"
       "  % Cook and Torrance's V-cavity masking and shadowing.\n"
       "  G = zeros(size(g.v_dot_h));\n"
       "  ok = g.v_dot_h > 0;\n"
       "  ch = g.cos_h(ok);\n"
       "  vh = g.v_dot_h(ok);\n"
       "  G(ok) = min(min(1, 2 .* ch .* g.cos_o(ok) ./ vh), 2 .* ch .* g.cos_i(ok) ./ vh);\n"
       "end\n"},
      {"alta_smith_beckmann_g1",
       "function G1 = alta_smith_beckmann_g1(alpha, c)\n"
       "  G1 = zeros(size(c));\n"
       "  ok = c > 0;\n"
       "  t = alta_tan_of_cos(c(ok));\n"
       "  v = ones(size(t));\n"
       "  k = t > 0;\n"
       "  a = (1 ./ t(k)) .* (1 ./ alpha);\n"
       "  v(k) = 2 .* (1 ./ (1 + erf(a) + exp(-a .* a) .* (1 ./ (a .* sqrt(pi)))));\n"
       "  G1(ok) = v;\n"
       "end\n"},
      {"alta_smith_ggx_g1",
       "function G1 = alta_smith_ggx_g1(alpha, c)\n"
       "  G1 = zeros(size(c));\n"
       "  ok = c > 0;\n"
       "  t = alta_tan_of_cos(c(ok));\n"
       "  G1(ok) = 2 .* (1 ./ (1 + sqrt(1 + alpha .* alpha .* (t .* t))));\n"
       "end\n"},
      {"alta_walter_g1",
       "function G1 = alta_walter_g1(alpha, c)\n"
       "  G1 = zeros(size(c));\n"
       "  ok = c > 0;\n"
       "  t = alta_tan_of_cos(c(ok));\n"
       "  v = ones(size(t));\n"
       "  k = t > 0;\n"
       "  a = (1 ./ t(k)) .* (1 ./ alpha);\n"
       "  w = ones(size(a));\n"
       "  j = a < 1.6;\n"
       "  a = a(j);\n"
       "  w(j) = (3.535 .* a + 2.181 .* a .* a) .* (1 ./ (1 + 2.276 .* a + 2.577 .* a .* a));\n"
       "  v(k) = w;\n"
       "  G1(ok) = v;\n"
       "end\n"},
      {"alta_sgd_g1",
       "function G1 = alta_sgd_g1(theta, lambda, c, k, theta0)\n"
       "  % SGD's shadowing for directions at angles theta from the normal.\n"
       "  G1 = ones(size(theta));\n"
       "  t = theta - theta0;\n"
       "  ok = t > 0;\n"
       "  e = c .* alta_pow(t(ok), k);\n"
       "  v = 1 + lambda .* (1 - exp(e));\n"
       "  v(v < 0) = 0;\n"
       "  v(v > 1) = 1;\n"
       "  % exp(e) overflows past 709: the clamp then gives 0 whenever lambda > 0.\n"
       "  if lambda > 0\n"
       "    v(e > 700) = 0;\n"
       "  else\n"
       "    v(e > 700) = 1;\n"
       "  end\n"
       "  G1(ok) = v;\n"
       "end\n"},
      {"alta_back_z",
       "function [kz, kxy2] = alta_back_z(g)\n"
       "  % The z of Schlick's back vector normalize(V.x - L.x, V.y - L.y, V.z + L.z),\n"
       "  % and kx^2 + ky^2; 0 where it is undefined.\n"
       "  x = g.Vx - g.Lx;\n"
       "  y = g.Vy - g.Ly;\n"
       "  z = g.Vz + g.Lz;\n"
       "  n = sqrt(x .* x + y .* y + z .* z);\n"
       "  kz = zeros(size(n));\n"
       "  kxy2 = zeros(size(n));\n"
       "  ok = n > 1e-12;\n"
       "  kz(ok) = z(ok) ./ n(ok);\n"
       "  kx = x(ok) ./ n(ok);\n"
       "  ky = y(ok) ./ n(ok);\n"
       "  kxy2(ok) = kx .* kx + ky .* ky;\n"
       "end\n"},
  };
  return h;
}

// Selects the rows where a function's C++ code does not return 0 at once.
std::string guarded(const std::string& condition) {
  return "  r = zeros(size(g.cos_i));\n  ok = " + condition + ";\n  g = alta_rows(g, ok);\n";
}
const char* const kLobe = "g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0";

const std::map<std::string, MatlabTranslation>& matlab_translations() {
  static const std::map<std::string, MatlabTranslation> t = [] {
    std::map<std::string, MatlabTranslation> m;
    const std::vector<std::string> rows = {"alta_rows"};
    m["lambert"] = {{},
                    "  r = zeros(size(g.cos_i));\n"
                    "  r(:) = kd .* (1 / pi);\n"};
    m["beckmann"] = {{"alta_rows", "alta_tan2_h"},
                     guarded("g.cos_h > 0") +
                         "  c2 = g.cos_h .* g.cos_h;\n"
                         "  a2 = alpha .* alpha;\n"
                         "  r(ok) = ks .* exp(-alta_tan2_h(g) ./ a2) .* (1 ./ ((4 .* pi .* c2 "
                         ".* c2) .* a2));\n"};
    m["blinn"] = {rows, guarded("g.cos_h > 0") + "  r(ok) = ks .* g.cos_h .^ n;\n"};
    m["blinn-phong-normalized"] = {
        rows, guarded("g.cos_h > 0") +
                  "  r(ok) = ks .* ((n + 2) .* (0.5 .* (1 / pi))) .* g.cos_h .^ n;\n"};
    m["lafortune"] = {{},
                      "  r = zeros(size(g.cos_i));\n"
                      "  d = cxy .* (g.Lx .* g.Vx + g.Ly .* g.Vy) + cz .* (g.Lz .* g.Vz);\n"
                      "  ok = d > 0;\n"
                      "  r(ok) = ks .* d(ok) .^ n;\n"};
    m["lafortune-aniso"] = {{},
                            "  r = zeros(size(g.cos_i));\n"
                            "  d = cx .* (g.Lx .* g.Vx) + cy .* (g.Ly .* g.Vy) + cz .* (g.Lz .* "
                            "g.Vz);\n"
                            "  ok = d > 0;\n"
                            "  r(ok) = ks .* d(ok) .^ n;\n"};
    const std::string ward_e = guarded(kLobe) +
                               "  hz2 = g.cos_h .* g.cos_h;\n"
                               "  hx2 = g.Hx .* g.Hx ./ hz2;\n"
                               "  hy2 = g.Hy .* g.Hy ./ hz2;\n"
                               "  e = hx2 .* (1 ./ (alpha_x .* alpha_x)) + hy2 .* (1 ./ (alpha_y .* "
                               "alpha_y));\n";
    const std::string ward_r =
        "  r(ok) = ks .* exp(-e) .* (1 ./ (nrm .* alpha_x .* alpha_y));\n";
    m["ward"] = {rows, ward_e + "  nrm = 4 .* pi .* sqrt(g.cos_i .* g.cos_o);\n" + ward_r};
    m["ward-duer"] = {rows, ward_e + "  nrm = 4 .* pi .* (g.cos_i .* g.cos_o);\n" + ward_r};
    const std::string ward_iso_r =
        "  r(ok) = ks .* exp(-alta_tan2_h(g) ./ a2) .* (1 ./ (nrm .* a2));\n";
    m["ward-iso"] = {{"alta_rows", "alta_tan2_h"},
                     guarded(kLobe) +
                         "  a2 = alpha .* alpha;\n"
                         "  nrm = 4 .* pi .* sqrt(g.cos_i .* g.cos_o);\n" +
                         ward_iso_r};
    m["ward-duer-iso"] = {{"alta_rows", "alta_tan2_h"},
                          guarded(kLobe) +
                              "  a2 = alpha .* alpha;\n"
                              "  nrm = 4 .* pi .* (g.cos_i .* g.cos_o);\n" +
                              ward_iso_r};
    m["ggx"] = {rows, guarded(kLobe) +
                          "  c2 = g.cos_h .* g.cos_h;\n"
                          "  s2 = g.Hx .* g.Hx + g.Hy .* g.Hy;\n"
                          "  a2 = alpha .* alpha;\n"
                          "  t = c2 .* a2 + s2;\n"
                          "  r(ok) = ks .* a2 .* (1 ./ ((4 .* pi .* g.cos_i .* g.cos_o) .* (t .* "
                          "t)));\n"};
    m["ggx-aniso"] = {rows, guarded(kLobe) +
                                "  t = (g.Hx .* g.Hx) .* (1 ./ (alpha_x .* alpha_x)) + (g.Hy .* "
                                "g.Hy) .* (1 ./ (alpha_y .* alpha_y)) + g.cos_h .* g.cos_h;\n"
                                "  r(ok) = ks .* (1 ./ ((4 .* pi .* g.cos_i .* g.cos_o) .* alpha_x "
                                ".* alpha_y .* (t .* t)));\n"};
    m["cook-torrance"] = {
        {"alta_rows", "alta_clamp01", "alta_schlick_weight", "alta_tan2_h", "alta_cavity"},
        guarded(kLobe) +
            "  c2 = g.cos_h .* g.cos_h;\n"
            "  m2 = m .* m;\n"
            "  f = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);\n"
            "  geometry = alta_cavity(g) ./ (pi .* pi .* c2 .* c2 .* g.cos_i .* g.cos_o);\n"
            "  r(ok) = ks .* f .* exp(-alta_tan2_h(g) ./ m2) .* (geometry .* (1 ./ "
            "m2));\n"};
    m["abc"] = {{"alta_rows", "alta_pow", "alta_sqrt", "alta_fresnel_dielectric", "alta_cavity"},
                guarded(kLobe) +
                    "  d = A .* alta_pow(1 + B .* (1 - g.cos_h), -C);\n"
                    "  geometry = alta_cavity(g) ./ (pi .* g.cos_i .* g.cos_o);\n"
                    "  r(ok) = alta_fresnel_dielectric(ior, g.v_dot_h) .* d .* geometry;\n"};
    m["sgd"] = {{"alta_rows", "alta_pow", "alta_clamp01", "alta_schlick_weight",
                 "alta_tan2_h", "alta_sgd_g1"},
                guarded(kLobe) +
                    "  vh = g.v_dot_h;\n"
                    "  f = f0 - vh .* f1 + alta_schlick_weight(vh) .* (1 - f0);\n"
                    "  c2 = g.cos_h .* g.cos_h;\n"
                    "  x = alpha + alta_tan2_h(g) .* (1 ./ alpha);\n"
                    "  d = kap .* exp(-x) .* (1 ./ alta_pow(x, p));\n"
                    "  shadow = alta_sgd_g1(acos(min(g.cos_i, 1)), lambda, c, k, theta0) .* "
                    "alta_sgd_g1(acos(min(g.cos_o, 1)), lambda, c, k, theta0);\n"
                    "  geometry = 1 ./ (pi .* pi .* c2 .* c2 .* g.cos_i .* g.cos_o);\n"
                    "  r(ok) = rhoS .* f .* d .* shadow .* geometry;\n"};
    const std::string as_f =
        guarded(std::string(kLobe) + " & g.v_dot_h > 0") +
        "  f = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);\n"
        "  geometry = 1 ./ (8 .* pi .* g.v_dot_h .* max(g.cos_i, g.cos_o));\n";
    m["ashikhmin-shirley"] = {{"alta_rows", "alta_clamp01", "alta_schlick_weight"},
                              as_f + "  r(ok) = ks .* (n + 1) .* g.cos_h .^ n .* f .* geometry;\n"};
    m["ashikhmin-shirley-aniso"] = {
        {"alta_rows", "alta_sqrt", "alta_clamp01", "alta_schlick_weight"},
        as_f +
            "  nrm = alta_sqrt((nu + 1) .* (nv + 1));\n"
            "  % At h = n the exponent is 0 / 0, but cos_h = 1 and the power is 1.\n"
            "  v = ks .* nrm .* f .* geometry;\n"
            "  s2 = g.Hx .* g.Hx + g.Hy .* g.Hy;\n"
            "  j = s2 > 1e-24;\n"
            "  e = nu .* (g.Hx(j) .* g.Hx(j) ./ s2(j)) + nv .* (g.Hy(j) .* g.Hy(j) ./ s2(j));\n"
            "  v(j) = ks .* nrm .* g.cos_h(j) .^ e .* f(j) .* geometry(j);\n"
            "  r(ok) = v;\n"};
    m["disney"] = {
        {"alta_rows", "alta_pow", "alta_sqrt", "alta_clamp01", "alta_schlick_weight"},
        guarded("g.cos_i > 0 & g.cos_o > 0") +
            "  nl = g.cos_i;\n"
            "  nv = g.cos_o;\n"
            "  nh = g.cos_h;\n"
            "  lh = g.v_dot_h;\n"
            "  cdlin = alta_pow(baseColor, 2.2);\n"
            "  cspec0 = (specular .* 0.08) .* (1 - metallic) + cdlin .* metallic;\n"
            "  fl = alta_schlick_weight(nl);\n"
            "  fv = alta_schlick_weight(nv);\n"
            "  fd90 = 0.5 + (2 .* lh .* lh) .* roughness;\n"
            "  fd = ((1 - fl) + fd90 .* fl) .* ((1 - fv) + fd90 .* fv);\n"
            "  fss90 = (lh .* lh) .* roughness;\n"
            "  fss = ((1 - fl) + fss90 .* fl) .* ((1 - fv) + fss90 .* fv);\n"
            "  ss = 1.25 .* (fss .* (1 ./ (nl + nv) - 0.5) + 0.5);\n"
            "  aspect = alta_sqrt(1 - anisotropic .* 0.9);\n"
            "  ax = (roughness .* roughness) .* (1 ./ aspect);\n"
            "  ay = (roughness .* roughness) .* aspect;\n"
            "  % Not max(): it would replace a NaN, which C++'s comparison keeps.\n"
            "  if ax < 0.001\n"
            "    ax = 0.001;\n"
            "  end\n"
            "  if ay < 0.001\n"
            "    ay = 0.001;\n"
            "  end\n"
            "  hx = g.Hx .* (1 ./ ax);\n"
            "  hy = g.Hy .* (1 ./ ay);\n"
            "  t = hx .* hx + hy .* hy + nh .* nh;\n"
            "  ds = 1 ./ (pi .* ax .* ay .* (t .* t));\n"
            "  fh = alta_schlick_weight(lh);\n"
            "  fs = cspec0 .* (1 - fh) + fh;\n"
            "  lx = g.Lx .* ax;\n"
            "  ly = g.Ly .* ay;\n"
            "  vx = g.Vx .* ax;\n"
            "  vy = g.Vy .* ay;\n"
            "  gs = (1 ./ (nl + sqrt(lx .* lx + ly .* ly + nl .* nl))) .* (1 ./ (nv + sqrt(vx .* "
            "vx + vy .* vy + nv .* nv)));\n"
            "  fsheen = fh .* sheen;\n"
            "  a = 0.1 .* (1 - clearcoatGloss) + 0.001 .* clearcoatGloss;\n"
            "  if a >= 1\n"
            "    dr = 1 / pi;\n"
            "  else\n"
            "    a2 = a .* a;\n"
            "    dr = (a2 - 1) .* (1 ./ (pi .* log(a2) .* (1 + (a2 - 1) .* (nh .* nh))));\n"
            "  end\n"
            "  fr = 0.04 .* (1 - fh) + fh;\n"
            "  b = nl .* nl;\n"
            "  grl = 1 ./ (nl + sqrt(0.0625 + b - 0.0625 .* b));\n"
            "  b = nv .* nv;\n"
            "  grv = 1 ./ (nv + sqrt(0.0625 + b - 0.0625 .* b));\n"
            "  gr = grl .* grv;\n"
            "  diffuse = ((1 / pi) .* cdlin) .* (fd .* (1 - subsurface) + ss .* subsurface) + "
            "fsheen;\n"
            "  r(ok) = diffuse .* (1 - metallic) + gs .* fs .* ds + clearcoat .* (0.25 .* gr .* "
            "fr) .* dr;\n"};
    m["retro-blinn"] = {{"alta_back_z"},
                        "  r = zeros(size(g.cos_i));\n"
                        "  kz = alta_back_z(g);\n"
                        "  ok = kz > 0;\n"
                        "  r(ok) = ks .* kz(ok) .^ n;\n"};
    m["retro-beckmann"] = {{"alta_back_z"},
                           "  r = zeros(size(g.cos_i));\n"
                           "  [kz, kxy2] = alta_back_z(g);\n"
                           "  ok = kz > 0;\n"
                           "  c2 = kz(ok) .* kz(ok);\n"
                           "  a2 = alpha .* alpha;\n"
                           "  r(ok) = ks .* exp(-(kxy2(ok) ./ c2) ./ a2) .* (1 ./ ((4 .* pi .* c2 "
                           ".* c2) .* a2));\n"};
    m["retro-schlick"] = {{"alta_clamp01", "alta_schlick_weight"},
                          "  lr = -g.Lx .* g.Vx - g.Ly .* g.Vy + g.Lz .* g.Vz;\n"
                          "  % max(0, x) is std::max(0.0, x) here: both give 0 for a NaN.\n"
                          "  kr = sqrt(max(0, 0.5 .* (1 + lr)));\n"
                          "  r = f0 + (1 - f0) .* alta_schlick_weight(kr);\n"};
    m["schlick"] = {{"alta_clamp01", "alta_schlick_weight"},
                    "  r = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);\n"};
    m["fresnel"] = {{"alta_sqrt", "alta_clamp01", "alta_fresnel_dielectric"},
                    "  r = alta_fresnel_dielectric(eta, alta_clamp01(g.v_dot_h));\n"};
    m["smith-beckmann"] = {{"alta_tan_of_cos", "alta_smith_beckmann_g1"},
                           "  r = alta_smith_beckmann_g1(alpha, g.cos_i) .* "
                           "alta_smith_beckmann_g1(alpha, g.cos_o);\n"};
    m["smith-ggx"] = {{"alta_tan_of_cos", "alta_smith_ggx_g1"},
                      "  r = alta_smith_ggx_g1(alpha, g.cos_i) .* alta_smith_ggx_g1(alpha, "
                      "g.cos_o);\n"};
    m["walter"] = {{"alta_tan_of_cos", "alta_walter_g1"},
                   "  r = alta_walter_g1(alpha, g.cos_i) .* alta_walter_g1(alpha, g.cos_o);\n"};
    m["v-cavity"] = {{"alta_rows", "alta_cavity"},
                     guarded("g.cos_i > 0 & g.cos_o > 0") + "  r(ok) = alta_cavity(g);\n"};
    return m;
  }();
  return t;
}

std::string matlab_function_name(const std::string& component) {
  std::string s = "alta_" + component;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

// Keywords of Octave and MATLAB, which cannot name a function.
bool is_keyword(const std::string& s) {
  static const std::set<std::string> k = {
      "break", "case", "catch", "classdef", "continue", "do", "else", "elseif", "end",
      "end_try_catch", "end_unwind_protect", "endclassdef", "endenumeration", "endevents",
      "endfor", "endfunction", "endif", "endmethods", "endparfor", "endproperties", "endspmd",
      "endswitch", "endwhile", "enumeration", "events", "for", "function", "global", "if",
      "methods", "otherwise", "parfor", "persistent", "properties", "return", "spmd", "switch",
      "try", "until", "unwind_protect", "unwind_protect_cleanup", "while"};
  return k.count(s) > 0;
}

// A literal that reads back as v: the shortest round-trip form.
std::string matlab_literal(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw DataError("parameter " + in_quotes(what) + " is not finite: it cannot be exported");
  return io::format_double(v);
}

// The geometry of N samples, as Geometry::from_cartesian computes it.
const char* const kGeometry =
    "function g = alta_geometry(V, L)\n"
    "  % Geometry::from_cartesian, one row per sample.\n"
    "  g.Vx = V(:, 1);\n"
    "  g.Vy = V(:, 2);\n"
    "  g.Vz = V(:, 3);\n"
    "  g.Lx = L(:, 1);\n"
    "  g.Ly = L(:, 2);\n"
    "  g.Lz = L(:, 3);\n"
    "  hx = g.Vx + g.Lx;\n"
    "  hy = g.Vy + g.Ly;\n"
    "  hz = g.Vz + g.Lz;\n"
    "  n = sqrt(hx .* hx + hy .* hy + hz .* hz);\n"
    "  % The half vector is the normal where V = -L.\n"
    "  ok = n > 1e-12;\n"
    "  g.Hx = zeros(size(n));\n"
    "  g.Hy = zeros(size(n));\n"
    "  g.Hz = ones(size(n));\n"
    "  g.Hx(ok) = hx(ok) ./ n(ok);\n"
    "  g.Hy(ok) = hy(ok) ./ n(ok);\n"
    "  g.Hz(ok) = hz(ok) ./ n(ok);\n"
    "  g.cos_o = g.Vz;\n"
    "  g.cos_i = g.Lz;\n"
    "  g.cos_h = g.Hz;\n"
    "  g.v_dot_h = g.Vx .* g.Hx + g.Vy .* g.Hy + g.Vz .* g.Hz;\n"
    "  g.v_dot_l = g.Vx .* g.Lx + g.Vy .* g.Ly + g.Vz .* g.Lz;\n"
    "end\n";

}  // namespace

bool has_matlab_translation(const std::string& component_name) {
  return matlab_translations().count(component_name) > 0;
}

void MatlabOptions::validate() const {
  const std::string what = "the function name " + in_quotes(name);
  if (name.empty()) throw UsageError("the function name is empty; try --name alta_brdf");
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  bool ok = letter(name[0]);
  for (char c : name) ok &= letter(c) || (c >= '0' && c <= '9') || c == '_';
  if (!ok)
    throw UsageError(what +
                     " is not an identifier: a letter, then letters, digits or '_' (alta_brdf)");
  // MATLAB's namelengthmax: a longer name is cut, and no longer names its file.
  if (name.size() > 63)
    throw UsageError(what + " has " + std::to_string(name.size()) +
                     " characters; MATLAB allows at most 63");
  if (is_keyword(name)) throw UsageError(what + " is a keyword of Octave and MATLAB");
  bool taken = name == "alta_geometry";
  for (const auto& [helper, text] : matlab_helpers()) taken |= name == helper;
  for (const auto& [component, tr] : matlab_translations())
    taken |= name == matlab_function_name(component);
  if (taken) throw UsageError(what + " is taken by a function the file defines for itself");
}

std::string export_matlab(const Model& model, const MatlabOptions& options) {
  if (model.rational()) return export_rational_matlab(model, options);
  options.validate();
  for (const auto& term : model.terms())
    for (const auto& inst : term.factors)
      if (!has_matlab_translation(inst.component->info().name))
        throw DataError("component " + in_quotes(inst.component->info().name) +
                        " has no Octave/MATLAB translation yet");

  const int channels = model.channels();
  const std::string C = std::to_string(channels);
  std::string params, once, functions;
  std::set<std::string> helpers_needed, components_done;
  // Per channel, the statements that compute it.
  std::vector<std::string> channel_code(static_cast<std::size_t>(channels));
  // Model::evaluate's shape cache: a component scaled by its first
  // parameter, whose other parameters are all shared, is evaluated once
  // with a scale of 1 and multiplied by each channel's scale (which rounds
  // differently from evaluating it per channel). Only the first
  // kMaxCachedShapes components in model order are cached.
  std::size_t flat = 0;
  int value_count = 0;
  for (std::size_t t = 0; t < model.terms().size(); ++t) {
    const auto& term = model.terms()[t];
    for (std::size_t f = 0; f < term.factors.size(); ++f, ++flat) {
      const auto& inst = term.factors[f];
      const auto& info = inst.component->info();
      const MatlabTranslation& tr = matlab_translations().at(info.name);
      const std::string fn = matlab_function_name(info.name);
      for (const auto& h : tr.needs) helpers_needed.insert(h);
      if (components_done.insert(info.name).second) {
        std::string signature;
        for (const auto& p : info.parameters) signature += p.name + ", ";
        functions += "\nfunction r = " + fn + "(" + signature + "g)\n  % " + info.name + ": " +
                     info.formula + "\n" + tr.body + "end\n";
      }
      bool all_shared = true, others_shared = !inst.parameters.empty();
      for (std::size_t k = 0; k < inst.parameters.size(); ++k) {
        const Parameter& p = inst.parameters[k];
        all_shared &= p.shared();
        if (k > 0) others_shared &= p.shared();
        for (std::size_t v = 0; v < p.values.size(); ++v) {
          const int channel = p.shared() ? -1 : static_cast<int>(v);
          const std::string what =
              inst.label + "." + p.name + (channel >= 0 ? "[" + std::to_string(v) + "]" : "");
          const std::string id = parameter_identifier(inst.label, p.name, channel);
          if (id == options.name)
            throw UsageError("the function name " + in_quotes(options.name) +
                             " is taken by the parameter " + in_quotes(what));
          params += "  " + id + " = " +
                    matlab_literal(p.values[v], what) + ";  % " + what +
                    (p.fixed ? " (fixed)" : "") + "\n";
        }
      }
      const auto args = [&](int c, bool unit_scale) {
        std::string a;
        for (std::size_t k = 0; k < inst.parameters.size(); ++k) {
          const Parameter& p = inst.parameters[k];
          a += (k == 0 && unit_scale ? std::string("1")
                                     : parameter_identifier(inst.label, p.name,
                                                            p.shared() ? -1 : c)) +
               ", ";
        }
        return a + "g";
      };
      const bool shape = flat < kMaxCachedShapes && info.scaled_by_first && others_shared;
      const std::string value = "f" + std::to_string(++value_count);
      if (shape) {
        once += "  " + value + " = " + fn + "(" + args(0, true) + ");  % " + inst.label +
                ", scaled per channel by " + inst.parameters[0].name + "\n";
      } else if (all_shared) {
        // The same in every channel (no parameter, or shared ones only).
        once += "  " + value + " = " + fn + "(" + args(0, false) + ");  % " + inst.label + "\n";
      }
      for (int c = 0; c < channels; ++c) {
        std::string factor;
        if (shape)
          factor = parameter_identifier(inst.label, inst.parameters[0].name,
                                        inst.parameters[0].shared() ? -1 : c) +
                   " .* " + value;
        else if (all_shared)
          factor = value;
        else
          factor = fn + "(" + args(c, false) + ")";
        auto& code = channel_code[static_cast<std::size_t>(c)];
        code += f == 0 ? "  p = " + factor + ";\n" : "  p = p .* " + factor + ";\n";
        if (f + 1 == term.factors.size()) code += t == 0 ? "  s = p;\n" : "  s = s + p;\n";
      }
    }
  }

  const std::string& name = options.name;
  std::string upper = name;
  for (char& c : upper)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  std::string out = "function rho = " + name + "(V, L)\n";
  out += "% " + upper + "  The model '" + model.expression() + "' (" + C +
         (channels == 1 ? " channel" : " channels") + "), written by alta-export-matlab.\n";
  out += "%   rho = " + name +
         "(V, L) is the BRDF, without the cosine factor, at N pairs of\n"
         "%   directions: the rows of V (toward the viewer) and L (toward the light),\n"
         "%   N-by-3 matrices of unit vectors in the model's frame (normal +z, tangent\n"
         "%   +x). rho is N-by-" +
         C +
         ", one column per channel. It computes what libalta's\n"
         "%   Model::evaluate does, with the parameter values below.\n"
         "%   GNU Octave and MATLAB look for this function in the file " +
         name + ".m.\n";
  out +=
      "  if ~ismatrix(V) || ~ismatrix(L) || size(V, 2) ~= 3 || size(L, 2) ~= 3 || "
      "size(V, 1) ~= size(L, 1)\n"
      "    error('" +
      name +
      ": V and L must be N-by-3 matrices with the same number of rows');\n"
      "  end\n";
  out += "  % The model's parameters.\n" + params;
  out += "  g = alta_geometry(double(V), double(L));\n";
  if (!once.empty()) out += "  % Components evaluated once for every channel.\n" + once;
  out += "  rho = zeros(size(V, 1), " + C + ");\n";
  for (int c = 0; c < channels; ++c)
    out += "  % channel " + std::to_string(c) + "\n" + channel_code[static_cast<std::size_t>(c)] +
           "  rho(:, " + std::to_string(c + 1) + ") = s;\n";
  out += "end\n\n";
  out += kGeometry;
  for (const auto& [helper, text] : matlab_helpers())
    if (helpers_needed.count(helper)) out += "\n" + text;
  out += functions;
  return out;
}

}  // namespace alta::model
