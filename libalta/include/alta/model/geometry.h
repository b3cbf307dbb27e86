// The geometry of one sample, as models see it.
//
// Models are functions of a pair of directions. Before fitting, every
// sample's coordinates are converted once to directions (CARTESIAN: V
// toward the viewer, L toward the light, normal +z, tangent +x); at each
// evaluation the quantities most models use are derived from them, in
// double precision: they do not depend on the parameters being fitted.
#pragma once

#include <cmath>

namespace alta::model {

struct Geometry {
  double V[3];  // toward the viewer (wo)
  double L[3];  // toward the light (wi)
  double H[3];  // half vector, normalized; the normal when V = -L
  double cos_o;   // V.z
  double cos_i;   // L.z
  double cos_h;   // H.z
  double v_dot_h; // V.H = L.H
  double v_dot_l; // V.L

  // From a CARTESIAN sample [V.x, V.y, V.z, L.x, L.y, L.z].
  static Geometry from_cartesian(const double* d) {
    Geometry g;
    for (int k = 0; k < 3; ++k) {
      g.V[k] = d[k];
      g.L[k] = d[3 + k];
    }
    double h[3] = {d[0] + d[3], d[1] + d[4], d[2] + d[5]};
    const double n = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    if (n > 1e-12) {
      for (int k = 0; k < 3; ++k) g.H[k] = h[k] / n;
    } else {
      g.H[0] = 0;
      g.H[1] = 0;
      g.H[2] = 1;
    }
    g.cos_o = g.V[2];
    g.cos_i = g.L[2];
    g.cos_h = g.H[2];
    g.v_dot_h = g.V[0] * g.H[0] + g.V[1] * g.H[1] + g.V[2] * g.H[2];
    g.v_dot_l = g.V[0] * g.L[0] + g.V[1] * g.L[1] + g.V[2] * g.L[2];
    return g;
  }
};

}  // namespace alta::model
