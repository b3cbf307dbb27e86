// The GLSL translations of libalta/src/model/components/ggx.h, function
// for function (see libalta/src/export/README.md).

float alta_ggx(float ks, float alpha, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float c2 = g.cos_h * g.cos_h;
  float s2 = g.H.x * g.H.x + g.H.y * g.H.y;
  float a2 = alpha * alpha;
  float t = c2 * a2 + s2;
  return ks * a2 / ((4.0 * ALTA_PI * g.cos_i * g.cos_o) * (t * t));
}

float alta_ggx_aniso(float ks, float alpha_x, float alpha_y, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float t = (g.H.x * g.H.x) / (alpha_x * alpha_x) + (g.H.y * g.H.y) / (alpha_y * alpha_y) + g.cos_h * g.cos_h;
  return ks / ((4.0 * ALTA_PI * g.cos_i * g.cos_o) * alpha_x * alpha_y * (t * t));
}
