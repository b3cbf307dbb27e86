// The GLSL translations of libalta/src/model/components/beckmann.h, function
// for function (see libalta/src/export/README.md).

float alta_beckmann(float ks, float alpha, AltaGeometry g) {
  if (!(g.cos_h > 0.0)) return 0.0;
  float c2 = g.cos_h * g.cos_h;
  float a2 = alpha * alpha;
  return ks * exp(-alta_tan2_h(g) / a2) / ((4.0 * ALTA_PI * c2 * c2) * a2);
}
