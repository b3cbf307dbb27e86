// The GLSL translations of libalta/src/model/components/blinn.h, function
// for function (see libalta/src/export/README.md).

float alta_blinn(float ks, float n, AltaGeometry g) {
  if (!(g.cos_h > 0.0)) return 0.0;
  return ks * pow(g.cos_h, n);
}

float alta_blinn_phong_normalized(float ks, float n, AltaGeometry g) {
  if (!(g.cos_h > 0.0)) return 0.0;
  return ks * ((n + 2.0) * (0.5 / ALTA_PI)) * pow(g.cos_h, n);
}
