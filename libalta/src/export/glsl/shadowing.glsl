// The GLSL translations of libalta/src/model/components/shadowing.h, function
// for function (see libalta/src/export/README.md).

float alta_smith_beckmann(float alpha, AltaGeometry g) {
  return alta_smith_beckmann_g1(alpha, g.cos_i) * alta_smith_beckmann_g1(alpha, g.cos_o);
}

float alta_smith_ggx(float alpha, AltaGeometry g) {
  return alta_smith_ggx_g1(alpha, g.cos_i) * alta_smith_ggx_g1(alpha, g.cos_o);
}

float alta_v_cavity(AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0)) return 0.0;
  return alta_cavity(g);
}

float alta_walter(float alpha, AltaGeometry g) {
  return alta_walter_g1(alpha, g.cos_i) * alta_walter_g1(alpha, g.cos_o);
}
