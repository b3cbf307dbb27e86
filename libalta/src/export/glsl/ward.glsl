// The GLSL translations of libalta/src/model/components/ward.h, function
// for function (see libalta/src/export/README.md).

float alta_ward(float ks, float alpha_x, float alpha_y, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float hz2 = g.cos_h * g.cos_h;
  float hx2 = g.H.x * g.H.x / hz2;
  float hy2 = g.H.y * g.H.y / hz2;
  float e = hx2 / (alpha_x * alpha_x) + hy2 / (alpha_y * alpha_y);
  float norm = 4.0 * ALTA_PI * sqrt(g.cos_i * g.cos_o);
  return ks * exp(-e) / (norm * alpha_x * alpha_y);
}

float alta_ward_duer(float ks, float alpha_x, float alpha_y, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float hz2 = g.cos_h * g.cos_h;
  float hx2 = g.H.x * g.H.x / hz2;
  float hy2 = g.H.y * g.H.y / hz2;
  float e = hx2 / (alpha_x * alpha_x) + hy2 / (alpha_y * alpha_y);
  float norm = 4.0 * ALTA_PI * (g.cos_i * g.cos_o);
  return ks * exp(-e) / (norm * alpha_x * alpha_y);
}

float alta_ward_duer_iso(float ks, float alpha, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float a2 = alpha * alpha;
  float norm = 4.0 * ALTA_PI * (g.cos_i * g.cos_o);
  return ks * exp(-alta_tan2_h(g) / a2) / (norm * a2);
}

float alta_ward_iso(float ks, float alpha, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float a2 = alpha * alpha;
  float norm = 4.0 * ALTA_PI * sqrt(g.cos_i * g.cos_o);
  return ks * exp(-alta_tan2_h(g) / a2) / (norm * a2);
}
