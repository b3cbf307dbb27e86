// The GLSL translations of libalta/src/model/components/ashikhmin_shirley.h, function
// for function (see libalta/src/export/README.md).

// Its guard also needs v.h > 0, by which it divides.
float alta_ashikhmin_shirley(float ks, float f0, float n, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0 && g.v_dot_h > 0.0)) return 0.0;
  float f = f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);
  float geometry = 1.0 / (8.0 * ALTA_PI * g.v_dot_h * max(g.cos_i, g.cos_o));
  return ks * (n + 1.0) * pow(g.cos_h, n) * f * geometry;
}

// At h = n the exponent is 0 / 0 while cos_h^e = 1: the C++ returns the
// lobe without the power when hx^2 + hy^2 <= 1e-24, and so does this.
float alta_ashikhmin_shirley_aniso(float ks, float f0, float nu, float nv, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0 && g.v_dot_h > 0.0)) return 0.0;
  float f = f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);
  float geometry = 1.0 / (8.0 * ALTA_PI * g.v_dot_h * max(g.cos_i, g.cos_o));
  float norm = sqrt((nu + 1.0) * (nv + 1.0));
  float s2 = g.H.x * g.H.x + g.H.y * g.H.y;
  if (!(s2 > 1.0e-24)) return ks * norm * f * geometry;
  float e = nu * (g.H.x * g.H.x / s2) + nv * (g.H.y * g.H.y / s2);
  return ks * norm * pow(g.cos_h, e) * f * geometry;
}
