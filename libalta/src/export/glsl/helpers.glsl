// The functions the GLSL translations call, in an order where each calls
// only earlier ones; an export includes those its components need.
//
// Two places differ from the C++, both because GLSL lacks what it has:
// GLSL has no erf (alta_erf approximates it), and a float's exp overflows
// past 88.7 (alta_sgd_g1).

float alta_schlick_weight(float c) {
  float m = clamp(1.0 - c, 0.0, 1.0);
  float m2 = m * m;
  return m2 * m2 * m;
}

float alta_fresnel_dielectric(float eta, float c) {
  float g = sqrt(eta * eta + (c * c - 1.0));
  float gmc = g - c;
  float gpc = g + c;
  float r = (c * gpc - 1.0) / (c * gmc + 1.0);
  return 0.5 * (gmc * gmc) / (gpc * gpc) * (1.0 + r * r);
}

float alta_tan2_h(AltaGeometry g) {
  return (g.H.x * g.H.x + g.H.y * g.H.y) / (g.H.z * g.H.z);
}

float alta_tan_of_cos(float c) {
  float s2 = 1.0 - c * c;
  return s2 > 0.0 ? sqrt(s2) / c : 0.0;
}

float alta_cavity(AltaGeometry g) {
  if (!(g.v_dot_h > 0.0)) return 0.0;
  return min(1.0, min(2.0 * g.cos_h * g.cos_o / g.v_dot_h, 2.0 * g.cos_h * g.cos_i / g.v_dot_h));
}

// Numerical Recipes' erfc (fractional error below 1.2e-7), the one
// approximation in the shader: smith-beckmann uses it.
float alta_erf(float x) {
  float z = abs(x);
  float t = 1.0 / (1.0 + 0.5 * z);
  float r = t * exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))));
  return x >= 0.0 ? 1.0 - r : r - 1.0;
}

float alta_smith_beckmann_g1(float alpha, float c) {
  if (!(c > 0.0)) return 0.0;
  float t = alta_tan_of_cos(c);
  if (!(t > 0.0)) return 1.0;
  float a = (1.0 / t) / alpha;
  return 2.0 / (1.0 + alta_erf(a) + exp(-a * a) / (a * sqrt(ALTA_PI)));
}

float alta_smith_ggx_g1(float alpha, float c) {
  if (!(c > 0.0)) return 0.0;
  float t = alta_tan_of_cos(c);
  return 2.0 / (1.0 + sqrt(1.0 + alpha * alpha * (t * t)));
}

float alta_walter_g1(float alpha, float c) {
  if (!(c > 0.0)) return 0.0;
  float t = alta_tan_of_cos(c);
  if (!(t > 0.0)) return 1.0;
  float a = (1.0 / t) / alpha;
  if (!(a < 1.6)) return 1.0;
  return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
}

// Schlick's back vector K (common.h's BackVector); the zero vector where
// it is undefined, which fails the lobes' K.z > 0 test as !valid does.
vec3 alta_back_vector(AltaGeometry g) {
  vec3 b = vec3(g.V.x - g.L.x, g.V.y - g.L.y, g.V.z + g.L.z);
  float n = length(b);
  return n > 1.0e-12 ? b / n : vec3(0.0);
}

// disney's clearcoat shadowing, Smith GGX with alpha^2 = 0.0625.
float alta_disney_smith_ggx(float c) {
  float b = c * c;
  return 1.0 / (c + sqrt(0.0625 + b - 0.0625 * b));
}

// sgd's shadowing returns its limit where exp(e) overflows; the C++ tests
// e > 700 (double), the shader e > 88 (float, whose exp overflows past
// 88.7). The two differ only for 0 < lambda < exp(-88) = 6e-39, which a
// float cannot hold as a normal number anyway.
float alta_sgd_g1(float theta, float lambda, float c, float k, float theta0) {
  float t = theta - theta0;
  if (!(t > 0.0)) return 1.0;
  float e = c * pow(t, k);
  if (e > 88.0) return lambda > 0.0 ? 0.0 : 1.0;
  float g1 = 1.0 + lambda * (1.0 - exp(e));
  if (g1 < 0.0) return 0.0;
  if (g1 > 1.0) return 1.0;
  return g1;
}
