// The GLSL translations of libalta/src/model/components/lambert.h, function
// for function (see libalta/src/export/README.md).

float alta_lambert(float kd, AltaGeometry g) {
  return kd * (1.0 / ALTA_PI);
}
