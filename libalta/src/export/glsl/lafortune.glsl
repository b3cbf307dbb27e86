// The GLSL translations of libalta/src/model/components/lafortune.h, function
// for function (see libalta/src/export/README.md).

float alta_lafortune(float ks, float cxy, float cz, float n, AltaGeometry g) {
  float d = cxy * (g.L.x * g.V.x + g.L.y * g.V.y) + cz * (g.L.z * g.V.z);
  if (!(d > 0.0)) return 0.0;
  return ks * pow(d, n);
}

float alta_lafortune_aniso(float ks, float cx, float cy, float cz, float n, AltaGeometry g) {
  float d = cx * (g.L.x * g.V.x) + cy * (g.L.y * g.V.y) + cz * (g.L.z * g.V.z);
  if (!(d > 0.0)) return 0.0;
  return ks * pow(d, n);
}
