// The GLSL translations of libalta/src/model/components/fresnel.h, function
// for function (see libalta/src/export/README.md).

float alta_fresnel(float eta, AltaGeometry g) {
  return alta_fresnel_dielectric(eta, clamp(g.v_dot_h, 0.0, 1.0));
}

float alta_schlick(float f0, AltaGeometry g) {
  return f0 + (1.0 - f0) * alta_schlick_weight(g.v_dot_h);
}
