// The GLSL translations of libalta/src/model/components/retro.h, function
// for function (see libalta/src/export/README.md).

// The retro lobes are functions of K, not of H: their guard is K's.
float alta_retro_beckmann(float ks, float alpha, AltaGeometry g) {
  vec3 b = alta_back_vector(g);
  if (!(b.z > 0.0)) return 0.0;
  float c2 = b.z * b.z;
  float a2 = alpha * alpha;
  float t2 = (b.x * b.x + b.y * b.y) / c2;
  return ks * exp(-t2 / a2) * (1.0 / ((4.0 * ALTA_PI * c2 * c2) * a2));
}

float alta_retro_blinn(float ks, float n, AltaGeometry g) {
  vec3 b = alta_back_vector(g);
  if (!(b.z > 0.0)) return 0.0;
  return ks * pow(b.z, n);
}

// L.R with R = V's mirror image; the max() absorbs rounding below -1.
float alta_retro_schlick(float f0, AltaGeometry g) {
  float lr = -g.L.x * g.V.x - g.L.y * g.V.y + g.L.z * g.V.z;
  float kr = sqrt(max(0.0, 0.5 * (1.0 + lr)));
  return f0 + (1.0 - f0) * alta_schlick_weight(kr);
}
