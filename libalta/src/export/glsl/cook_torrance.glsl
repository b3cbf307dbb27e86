// The GLSL translations of libalta/src/model/components/cook_torrance.h, function
// for function (see libalta/src/export/README.md).

float alta_cook_torrance(float ks, float f0, float m, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float c2 = g.cos_h * g.cos_h;
  float m2 = m * m;
  float f = f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);
  float geometry = alta_cavity(g) / (ALTA_PI * ALTA_PI * c2 * c2 * g.cos_i * g.cos_o);
  return ks * f * exp(-alta_tan2_h(g) / m2) * (geometry / m2);
}
