// The GLSL translations of libalta/src/model/components/sgd.h, function
// for function (see libalta/src/export/README.md).

// sgd's parameter c is its shadowing scale: v.h is vh here.
float alta_sgd(float rhoS, float alpha, float p, float kap, float f0, float f1, float lambda, float c, float k, float theta0, AltaGeometry g) {
  if (!(g.cos_i > 0.0 && g.cos_o > 0.0 && g.cos_h > 0.0)) return 0.0;
  float vh = g.v_dot_h;
  float f = f0 - vh * f1 + alta_schlick_weight(vh) * (1.0 - f0);
  float c2 = g.cos_h * g.cos_h;
  float x = alpha + alta_tan2_h(g) * (1.0 / alpha);
  float d = kap * exp(-x) * (1.0 / pow(x, p));
  float shadow = alta_sgd_g1(acos(min(g.cos_i, 1.0)), lambda, c, k, theta0) *
                 alta_sgd_g1(acos(min(g.cos_o, 1.0)), lambda, c, k, theta0);
  float geometry = 1.0 / (ALTA_PI * ALTA_PI * c2 * c2 * g.cos_i * g.cos_o);
  return rhoS * f * d * shadow * geometry;
}
