// The GLSL translations of libalta/src/model/components/abc.h, function
// for function (see libalta/src/export/README.md).

float alta_abc(float A, float B, float C, float ior, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float d = A * pow(1.0 + B * (1.0 - g.cos_h), -C);
  float geometry = alta_cavity(g) / (ALTA_PI * g.cos_i * g.cos_o);
  return alta_fresnel_dielectric(ior, g.v_dot_h) * d * geometry;
}
