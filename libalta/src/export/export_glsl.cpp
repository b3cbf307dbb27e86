// alta-export-glsl's shader: each component translated by hand into a GLSL
// function of its parameters and of the geometry (the same quantities,
// computed the same way, as Geometry::from_cartesian), and BRDF() summing
// the terms' products per channel. Each translation follows its
// component's header line by line, guards included; the tests compile this
// GLSL as C++ and compare it with Model::evaluate.
//
// Every registered component has a translation. Two places differ from the
// C++, both because GLSL lacks what it has:
// - GLSL has no erf: smith-beckmann uses Numerical Recipes' erfc
//   (fractional error below 1.2e-7), the one approximation in the shader.
// - sgd's shadowing returns its limit where exp(e) overflows; the C++
//   tests e > 700 (double), the shader e > 88 (float, whose exp overflows
//   past 88.7). The two differ only for 0 < lambda < exp(-88) = 6e-39,
//   which a float cannot hold as a normal number anyway.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "alta/error.h"
#include "alta/export/export.h"
#include "export/export_rational.h"

namespace alta::model {

namespace {

struct Translation {
  std::vector<std::string> needs;  // helpers it calls, from kHelpers
  std::string body;                // statements; parameters named as in the header
};

// Helpers, in an order where each only calls earlier ones.
const std::vector<std::pair<std::string, std::string>>& helpers() {
  static const std::vector<std::pair<std::string, std::string>> h = {
      {"schlick_weight",
       "float alta_schlick_weight(float c) {\n"
       "  float m = clamp(1.0 - c, 0.0, 1.0);\n"
       "  float m2 = m * m;\n"
       "  return m2 * m2 * m;\n"
       "}\n"},
      {"fresnel_dielectric",
       "float alta_fresnel_dielectric(float eta, float c) {\n"
       "  float g = sqrt(eta * eta + (c * c - 1.0));\n"
       "  float gmc = g - c;\n"
       "  float gpc = g + c;\n"
       "  float r = (c * gpc - 1.0) / (c * gmc + 1.0);\n"
       "  return 0.5 * (gmc * gmc) / (gpc * gpc) * (1.0 + r * r);\n"
       "}\n"},
      {"tan2_h",
       "float alta_tan2_h(AltaGeometry g) {\n"
       "  return (g.H.x * g.H.x + g.H.y * g.H.y) / (g.H.z * g.H.z);\n"
       "}\n"},
      {"tan_of_cos",
       "float alta_tan_of_cos(float c) {\n"
       "  float s2 = 1.0 - c * c;\n"
       "  return s2 > 0.0 ? sqrt(s2) / c : 0.0;\n"
       "}\n"},
      {"v_cavity",
       "float alta_cavity(AltaGeometry g) {\n"
       "  if (!(g.v_dot_h > 0.0)) return 0.0;\n"
       "  return min(1.0, min(2.0 * g.cos_h * g.cos_o / g.v_dot_h, "
       "2.0 * g.cos_h * g.cos_i / g.v_dot_h));\n"
       "}\n"},
      {"erf",
       "float alta_erf(float x) {\n"
       "  float z = abs(x);\n"
       "  float t = 1.0 / (1.0 + 0.5 * z);\n"
       "  float r = t * exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * "
       "(0.09678418 + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 + "
       "t * (-0.82215223 + t * 0.17087277)))))))));\n"
       "  return x >= 0.0 ? 1.0 - r : r - 1.0;\n"
       "}\n"},
      {"smith_beckmann_g1",
       "float alta_smith_beckmann_g1(float alpha, float c) {\n"
       "  if (!(c > 0.0)) return 0.0;\n"
       "  float t = alta_tan_of_cos(c);\n"
       "  if (!(t > 0.0)) return 1.0;\n"
       "  float a = (1.0 / t) / alpha;\n"
       "  return 2.0 / (1.0 + alta_erf(a) + exp(-a * a) / (a * sqrt(ALTA_PI)));\n"
       "}\n"},
      {"smith_ggx_g1",
       "float alta_smith_ggx_g1(float alpha, float c) {\n"
       "  if (!(c > 0.0)) return 0.0;\n"
       "  float t = alta_tan_of_cos(c);\n"
       "  return 2.0 / (1.0 + sqrt(1.0 + alpha * alpha * (t * t)));\n"
       "}\n"},
      {"walter_g1",
       "float alta_walter_g1(float alpha, float c) {\n"
       "  if (!(c > 0.0)) return 0.0;\n"
       "  float t = alta_tan_of_cos(c);\n"
       "  if (!(t > 0.0)) return 1.0;\n"
       "  float a = (1.0 / t) / alpha;\n"
       "  if (!(a < 1.6)) return 1.0;\n"
       "  return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);\n"
       "}\n"},
      // Schlick's back vector K (common.h's BackVector); the zero vector where
      // it is undefined, which fails the lobes' K.z > 0 test as !valid does.
      {"back_vector",
       "vec3 alta_back_vector(AltaGeometry g) {\n"
       "  vec3 b = vec3(g.V.x - g.L.x, g.V.y - g.L.y, g.V.z + g.L.z);\n"
       "  float n = length(b);\n"
       "  return n > 1.0e-12 ? b / n : vec3(0.0);\n"
       "}\n"},
      // disney's clearcoat shadowing, Smith GGX with alpha^2 = 0.0625.
      {"disney_smith_ggx",
       "float alta_disney_smith_ggx(float c) {\n"
       "  float b = c * c;\n"
       "  return 1.0 / (c + sqrt(0.0625 + b - 0.0625 * b));\n"
       "}\n"},
      // See the file comment for the overflow threshold.
      {"sgd_g1",
       "float alta_sgd_g1(float theta, float lambda, float c, float k, float theta0) {\n"
       "  float t = theta - theta0;\n"
       "  if (!(t > 0.0)) return 1.0;\n"
       "  float e = c * pow(t, k);\n"
       "  if (e > 88.0) return lambda > 0.0 ? 0.0 : 1.0;\n"
       "  float g1 = 1.0 + lambda * (1.0 - exp(e));\n"
       "  if (g1 < 0.0) return 0.0;\n"
       "  if (g1 > 1.0) return 1.0;\n"
       "  return g1;\n"
       "}\n"},
  };
  return h;
}

const char* const kLobeGuard = "  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;\n";

const std::map<std::string, Translation>& translations() {
  static const std::map<std::string, Translation> t = [] {
    std::map<std::string, Translation> m;
    m["lambert"] = {{}, "  return kd * (1.0 / ALTA_PI);\n"};
    m["beckmann"] = {
        {"tan2_h"},
        "  if (!(g.cos_h > 0.0)) return 0.0;\n"
        "  float c2 = g.cos_h * g.cos_h;\n"
        "  float a2 = alpha * alpha;\n"
        "  return ks * exp(-alta_tan2_h(g) / a2) / ((4.0 * ALTA_PI * c2 * c2) * a2);\n"};
    m["blinn"] = {{},
                  "  if (!(g.cos_h > 0.0)) return 0.0;\n"
                  "  return ks * pow(g.cos_h, n);\n"};
    m["blinn-phong-normalized"] = {{},
                                   "  if (!(g.cos_h > 0.0)) return 0.0;\n"
                                   "  return ks * ((n + 2.0) * (0.5 / ALTA_PI)) * pow(g.cos_h, n);\n"};
    m["ggx"] = {{},
                std::string(kLobeGuard) +
                    "  float c2 = g.cos_h * g.cos_h;\n"
                    "  float s2 = g.H.x * g.H.x + g.H.y * g.H.y;\n"
                    "  float a2 = alpha * alpha;\n"
                    "  float t = c2 * a2 + s2;\n"
                    "  return ks * a2 / ((4.0 * ALTA_PI * g.cos_i * g.cos_o) * (t * t));\n"};
    m["ggx-aniso"] = {{},
                      std::string(kLobeGuard) +
                          "  float t = (g.H.x * g.H.x) / (alpha_x * alpha_x) + (g.H.y * g.H.y) / "
                          "(alpha_y * alpha_y) + g.cos_h * g.cos_h;\n"
                          "  return ks / ((4.0 * ALTA_PI * g.cos_i * g.cos_o) * alpha_x * alpha_y "
                          "* (t * t));\n"};
    m["schlick"] = {{"schlick_weight"}, "  return f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);\n"};
    m["smith-ggx"] = {{"tan_of_cos", "smith_ggx_g1"},
                      "  return alta_smith_ggx_g1(alpha, g.cos_i) * alta_smith_ggx_g1(alpha, "
                      "g.cos_o);\n"};
    m["smith-beckmann"] = {{"tan_of_cos", "erf", "smith_beckmann_g1"},
                           "  return alta_smith_beckmann_g1(alpha, g.cos_i) * "
                           "alta_smith_beckmann_g1(alpha, g.cos_o);\n"};
    m["walter"] = {{"tan_of_cos", "walter_g1"},
                   "  return alta_walter_g1(alpha, g.cos_i) * alta_walter_g1(alpha, g.cos_o);\n"};
    m["v-cavity"] = {{"v_cavity"},
                     "  if (!(g.cos_i > 0.0 && g.cos_o > 0.0)) return 0.0;\n"
                     "  return alta_cavity(g);\n"};
    m["fresnel"] = {{"fresnel_dielectric"},
                    "  return alta_fresnel_dielectric(eta, clamp(g.v_dot_h, 0.0, 1.0));\n"};
    const std::string ward_e =
        std::string(kLobeGuard) +
        "  float hz2 = g.cos_h * g.cos_h;\n"
        "  float hx2 = g.H.x * g.H.x / hz2;\n"
        "  float hy2 = g.H.y * g.H.y / hz2;\n"
        "  float e = hx2 / (alpha_x * alpha_x) + hy2 / (alpha_y * alpha_y);\n";
    m["ward"] = {{},
                 ward_e +
                     "  float norm = 4.0 * ALTA_PI * sqrt(g.cos_i * g.cos_o);\n"
                     "  return ks * exp(-e) / (norm * alpha_x * alpha_y);\n"};
    m["ward-duer"] = {{},
                      ward_e +
                          "  float norm = 4.0 * ALTA_PI * (g.cos_i * g.cos_o);\n"
                          "  return ks * exp(-e) / (norm * alpha_x * alpha_y);\n"};
    m["ward-iso"] = {{"tan2_h"},
                     std::string(kLobeGuard) +
                         "  float a2 = alpha * alpha;\n"
                         "  float norm = 4.0 * ALTA_PI * sqrt(g.cos_i * g.cos_o);\n"
                         "  return ks * exp(-alta_tan2_h(g) / a2) / (norm * a2);\n"};
    m["ward-duer-iso"] = {{"tan2_h"},
                          std::string(kLobeGuard) +
                              "  float a2 = alpha * alpha;\n"
                              "  float norm = 4.0 * ALTA_PI * (g.cos_i * g.cos_o);\n"
                              "  return ks * exp(-alta_tan2_h(g) / a2) / (norm * a2);\n"};
    m["cook-torrance"] = {{"schlick_weight", "tan2_h", "v_cavity"},
                          std::string(kLobeGuard) +
                              "  float c2 = g.cos_h * g.cos_h;\n"
                              "  float m2 = m * m;\n"
                              "  float f = f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);\n"
                              "  float geometry = alta_cavity(g) / (ALTA_PI * ALTA_PI * c2 * c2 "
                              "* g.cos_i * g.cos_o);\n"
                              "  return ks * f * exp(-alta_tan2_h(g) / m2) * (geometry "
                              "/ m2);\n"};
    m["abc"] = {{"fresnel_dielectric", "v_cavity"},
                std::string(kLobeGuard) +
                    "  float d = A * pow(1.0 + B * (1.0 - g.cos_h), -C);\n"
                    "  float geometry = alta_cavity(g) / (ALTA_PI * g.cos_i * g.cos_o);\n"
                    "  return alta_fresnel_dielectric(ior, g.v_dot_h) * d * geometry;\n"};
    m["lafortune"] = {{},
                      "  float d = cxy * (g.L.x * g.V.x + g.L.y * g.V.y) + cz * (g.L.z * g.V.z);\n"
                      "  if (!(d > 0.0)) return 0.0;\n"
                      "  return ks * pow(d, n);\n"};
    m["lafortune-aniso"] = {{},
                            "  float d = cx * (g.L.x * g.V.x) + cy * (g.L.y * g.V.y) + cz * (g.L.z "
                            "* g.V.z);\n"
                            "  if (!(d > 0.0)) return 0.0;\n"
                            "  return ks * pow(d, n);\n"};
    // Ashikhmin-Shirley: its guard also needs v.h > 0, by which it divides.
    const std::string ashikhmin_shirley =
        "  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0 && g.v_dot_h > 0.0)) return "
        "0.0;\n"
        "  float f = f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);\n"
        "  float geometry = 1.0 / (8.0 * ALTA_PI * g.v_dot_h * max(g.cos_i, g.cos_o));\n";
    m["ashikhmin-shirley"] = {{"schlick_weight"},
                              ashikhmin_shirley +
                                  "  return ks * (n + 1.0) * pow(g.cos_h, n) * f * geometry;\n"};
    // At h = n the exponent is 0 / 0 while cos_h^e = 1: the C++ returns the
    // lobe without the power when hx^2 + hy^2 <= 1e-24, and so does this.
    m["ashikhmin-shirley-aniso"] = {
        {"schlick_weight"},
        ashikhmin_shirley +
            "  float norm = sqrt((nu + 1.0) * (nv + 1.0));\n"
            "  float s2 = g.H.x * g.H.x + g.H.y * g.H.y;\n"
            "  if (!(s2 > 1.0e-24)) return ks * norm * f * geometry;\n"
            "  float e = nu * (g.H.x * g.H.x / s2) + nv * (g.H.y * g.H.y / s2);\n"
            "  return ks * norm * pow(g.cos_h, e) * f * geometry;\n"};
    // disney.h's evaluate, statement for statement (recip(x) as 1.0 / x).
    m["disney"] = {{"schlick_weight", "disney_smith_ggx"},
                   "  float nl = g.cos_i;\n"
                   "  float nv = g.cos_o;\n"
                   "  float nh = g.cos_h;\n"
                   "  float lh = g.v_dot_h;\n"
                   "  if (!(nl > 0.0 && nv > 0.0)) return 0.0;\n"
                   "  float cdlin = pow(baseColor, 2.2);\n"
                   "  float cspec0 = (specular * 0.08) * (1.0 - metallic) + cdlin * metallic;\n"
                   "  float fl = alta_schlick_weight(nl);\n"
                   "  float fv = alta_schlick_weight(nv);\n"
                   "  float fd90 = 0.5 + (2.0 * lh * lh) * roughness;\n"
                   "  float fd = ((1.0 - fl) + fd90 * fl) * ((1.0 - fv) + fd90 * fv);\n"
                   "  float fss90 = (lh * lh) * roughness;\n"
                   "  float fss = ((1.0 - fl) + fss90 * fl) * ((1.0 - fv) + fss90 * fv);\n"
                   "  float ss = 1.25 * (fss * (1.0 / (nl + nv) - 0.5) + 0.5);\n"
                   "  float aspect = sqrt(1.0 - anisotropic * 0.9);\n"
                   "  float ax = (roughness * roughness) * (1.0 / aspect);\n"
                   "  float ay = (roughness * roughness) * aspect;\n"
                   "  if (ax < 0.001) ax = 0.001;\n"
                   "  if (ay < 0.001) ay = 0.001;\n"
                   "  float hx = g.H.x * (1.0 / ax);\n"
                   "  float hy = g.H.y * (1.0 / ay);\n"
                   "  float t = hx * hx + hy * hy + nh * nh;\n"
                   "  float ds = 1.0 / (ALTA_PI * ax * ay * (t * t));\n"
                   "  float fh = alta_schlick_weight(lh);\n"
                   "  float fs = cspec0 * (1.0 - fh) + fh;\n"
                   "  float lx = g.L.x * ax;\n"
                   "  float ly = g.L.y * ay;\n"
                   "  float vx = g.V.x * ax;\n"
                   "  float vy = g.V.y * ay;\n"
                   "  float gs = (1.0 / (nl + sqrt(lx * lx + ly * ly + nl * nl))) *\n"
                   "             (1.0 / (nv + sqrt(vx * vx + vy * vy + nv * nv)));\n"
                   "  float fsheen = fh * sheen;\n"
                   "  float a = 0.1 * (1.0 - clearcoatGloss) + 0.001 * clearcoatGloss;\n"
                   "  float dr;\n"
                   "  if (a >= 1.0) {\n"
                   "    dr = 1.0 / ALTA_PI;\n"
                   "  } else {\n"
                   "    float a2 = a * a;\n"
                   "    dr = (a2 - 1.0) * (1.0 / (ALTA_PI * log(a2) * (1.0 + (a2 - 1.0) * (nh * "
                   "nh))));\n"
                   "  }\n"
                   "  float fr = 0.04 * (1.0 - fh) + fh;\n"
                   "  float gr = alta_disney_smith_ggx(nl) * alta_disney_smith_ggx(nv);\n"
                   "  float diffuse = ((1.0 / ALTA_PI) * cdlin) * (fd * (1.0 - subsurface) + ss "
                   "* subsurface) + fsheen;\n"
                   "  return diffuse * (1.0 - metallic) + gs * fs * ds + clearcoat * (0.25 * gr "
                   "* fr) * dr;\n"};
    // sgd's parameter c is its shadowing scale: v.h is vh here.
    m["sgd"] = {{"schlick_weight", "tan2_h", "sgd_g1"},
                std::string(kLobeGuard) +
                    "  float vh = g.v_dot_h;\n"
                    "  float f = f0 - vh * f1 + alta_schlick_weight(vh) * (1.0 - f0);\n"
                    "  float c2 = g.cos_h * g.cos_h;\n"
                    "  float x = alpha + alta_tan2_h(g) * (1.0 / alpha);\n"
                    "  float d = kap * exp(-x) * (1.0 / pow(x, p));\n"
                    "  float shadow = alta_sgd_g1(acos(min(g.cos_i, 1.0)), lambda, c, k, theta0) "
                    "*\n"
                    "                 alta_sgd_g1(acos(min(g.cos_o, 1.0)), lambda, c, k, theta0);\n"
                    "  float geometry = 1.0 / (ALTA_PI * ALTA_PI * c2 * c2 * g.cos_i * g.cos_o);\n"
                    "  return rhoS * f * d * shadow * geometry;\n"};
    // The retro lobes are functions of K, not of H: their guard is K's.
    m["retro-blinn"] = {{"back_vector"},
                        "  vec3 b = alta_back_vector(g);\n"
                        "  if (!(b.z > 0.0)) return 0.0;\n"
                        "  return ks * pow(b.z, n);\n"};
    m["retro-beckmann"] = {{"back_vector"},
                           "  vec3 b = alta_back_vector(g);\n"
                           "  if (!(b.z > 0.0)) return 0.0;\n"
                           "  float c2 = b.z * b.z;\n"
                           "  float a2 = alpha * alpha;\n"
                           "  float t2 = (b.x * b.x + b.y * b.y) / c2;\n"
                           "  return ks * exp(-t2 / a2) * (1.0 / ((4.0 * ALTA_PI * c2 * c2) * a2));\n"};
    // L.R with R = V's mirror image; the max() absorbs rounding below -1.
    m["retro-schlick"] = {{"schlick_weight"},
                          "  float lr = -g.L.x * g.V.x - g.L.y * g.V.y + g.L.z * g.V.z;\n"
                          "  float kr = sqrt(max(0.0, 0.5 * (1.0 + lr)));\n"
                          "  return f0 + (1.0 - f0) * alta_schlick_weight(kr);\n"};
    return m;
  }();
  return t;
}

// A GLSL float literal: always with a point (1.0, 1.0e-04).
std::string glsl_float(double v, const std::string& what) {
  if (!std::isfinite(v))
    throw DataError("parameter " + in_quotes(what) + " is not finite: it cannot be exported");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find('.') == std::string::npos) {
    const std::size_t e = s.find('e');
    s.insert(e == std::string::npos ? s.size() : e, ".0");
  }
  return s;
}

std::string function_name(const std::string& component) {
  std::string s = "alta_" + component;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

const char* const kPreamble =
    "const float ALTA_PI = 3.14159265358979323846;\n"
    "\n"
    "struct AltaGeometry {\n"
    "  vec3 V;\n"
    "  vec3 L;\n"
    "  vec3 H;\n"
    "  float cos_o;\n"
    "  float cos_i;\n"
    "  float cos_h;\n"
    "  float v_dot_h;\n"
    "  float v_dot_l;\n"
    "};\n"
    "\n"
    "AltaGeometry alta_geometry(vec3 v, vec3 l) {\n"
    "  AltaGeometry g;\n"
    "  g.V = v;\n"
    "  g.L = l;\n"
    "  vec3 h = v + l;\n"
    "  float n = length(h);\n"
    "  g.H = n > 1.0e-12 ? h / n : vec3(0.0, 0.0, 1.0);\n"
    "  g.cos_o = v.z;\n"
    "  g.cos_i = l.z;\n"
    "  g.cos_h = g.H.z;\n"
    "  g.v_dot_h = dot(v, g.H);\n"
    "  g.v_dot_l = dot(v, l);\n"
    "  return g;\n"
    "}\n";

}  // namespace

bool has_glsl_translation(const std::string& component_name) {
  return translations().count(component_name) > 0;
}

std::string export_glsl(const Model& model, const GlslOptions& options) {
  if (model.rational()) return export_rational_glsl(model, options);
  const int channels = model.channels();
  if (channels != 1 && channels != 3)
    throw DataError("the model has " + std::to_string(channels) +
                    " channels: GLSL export needs 1 (luminance) or 3 (RGB)");
  // Every registered component has a translation (the tests check it), but
  // a program linking libalta can build a Model of its own Component with
  // Model::from_terms.
  for (const auto& term : model.terms())
    for (const auto& inst : term.factors)
      if (!has_glsl_translation(inst.component->info().name))
        throw DataError("component " + in_quotes(inst.component->info().name) +
                        " has no GLSL translation");

  std::string parameters, constants;
  std::set<std::string> helpers_needed, components_done;
  std::string functions;
  std::vector<std::string> channel_sum(static_cast<std::size_t>(channels));
  for (const auto& term : model.terms()) {
    std::vector<std::string> products(static_cast<std::size_t>(channels));
    for (const auto& inst : term.factors) {
      const auto& info = inst.component->info();
      const Translation& tr = translations().at(info.name);
      for (const auto& h : tr.needs) helpers_needed.insert(h);
      if (components_done.insert(info.name).second) {
        std::string signature;
        for (const auto& p : info.parameters) signature += "float " + p.name + ", ";
        functions += "float " + function_name(info.name) + "(" + signature +
                     "AltaGeometry g) {\n" + tr.body + "}\n\n";
      }
      for (const Parameter& p : inst.parameters)
        for (std::size_t v = 0; v < p.values.size(); ++v) {
          const int channel = p.shared() ? -1 : static_cast<int>(v);
          const std::string id = parameter_identifier(inst.label, p.name, channel);
          const std::string what =
              inst.label + "." + p.name + (channel >= 0 ? "[" + std::to_string(v) + "]" : "");
          const double value = p.values[v];
          if (options.explorer && !p.fixed) {
            const double span = std::max(1.0, 2.0 * std::fabs(value));
            const double lo = std::isfinite(p.lower) ? p.lower : value - span;
            const double hi = std::isfinite(p.upper) ? p.upper : value + span;
            parameters += "float " + id + " " + glsl_float(lo, what) + " " +
                          glsl_float(hi, what) + " " + glsl_float(value, what) + "\n";
          } else {
            constants += "const float " + id + " = " + glsl_float(value, what) + ";  // " + what +
                         (p.fixed ? " (fixed)" : "") + "\n";
          }
        }
      for (int c = 0; c < channels; ++c) {
        std::string call = function_name(info.name) + "(";
        for (const Parameter& p : inst.parameters)
          call += parameter_identifier(inst.label, p.name, p.shared() ? -1 : c) + ", ";
        call += "g)";
        auto& prod = products[static_cast<std::size_t>(c)];
        prod += (prod.empty() ? "" : " * ") + call;
      }
    }
    for (int c = 0; c < channels; ++c) {
      auto& sum = channel_sum[static_cast<std::size_t>(c)];
      sum += (sum.empty() ? "" : "\n      + ") + products[static_cast<std::size_t>(c)];
    }
  }

  std::string shader = "// alta-export-glsl: the model '" + model.expression() + "' (" +
                       std::to_string(channels) + (channels == 1 ? " channel" : " channels") +
                       "), without the N.L factor.\n";
  shader += kPreamble;
  if (!constants.empty()) shader += "\n" + constants;
  shader += "\n";
  for (const auto& [name, text] : helpers())
    if (helpers_needed.count(name)) shader += text + "\n";
  shader += functions;
  shader +=
      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
      "  AltaGeometry g = alta_geometry(vec3(dot(V, X), dot(V, Y), dot(V, N)),\n"
      "                                 vec3(dot(L, X), dot(L, Y), dot(L, N)));\n";
  for (int c = 0; c < channels; ++c)
    shader += "  float c" + std::to_string(c) + " = " + channel_sum[static_cast<std::size_t>(c)] +
              ";\n";
  shader += channels == 3 ? "  return vec3(c0, c1, c2);\n" : "  return vec3(c0);\n";
  shader += "}\n";
  if (!options.explorer) return shader;
  return "analytic\n\n::begin parameters\n" + parameters + "::end parameters\n\n::begin shader\n" +
         shader + "::end shader\n";
}

}  // namespace alta::model
