#include "alta/color/srgb.h"

namespace alta::color {
namespace {

Matrix3 inverse(const Matrix3& m) {
  // Cofactors over the determinant: a 3 x 3 matrix needs no more, and the
  // sRGB matrix is far from singular.
  const auto c = [&](int r0, int c0, int r1, int c1) {
    return m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
  };
  const double det = m[0][0] * c(1, 1, 2, 2) - m[0][1] * c(1, 0, 2, 2) + m[0][2] * c(1, 0, 2, 1);
  return {{{c(1, 1, 2, 2) / det, -c(0, 1, 2, 2) / det, c(0, 1, 1, 2) / det},
           {-c(1, 0, 2, 2) / det, c(0, 0, 2, 2) / det, -c(0, 0, 1, 2) / det},
           {c(1, 0, 2, 1) / det, -c(0, 0, 2, 1) / det, c(0, 0, 1, 1) / det}}};
}

}  // namespace

const Matrix3& xyz_to_srgb() {
  // IEC 61966-2-1:1999, clause 5.2: linear R, G, B from X, Y, Z (Y = 1
  // for the white).
  static const Matrix3 m{{{3.2406, -1.5372, -0.4986},  //
                          {-0.9689, 1.8758, 0.0415},
                          {0.0557, -0.2040, 1.0570}}};
  return m;
}

const Matrix3& srgb_to_xyz() {
  static const Matrix3 m = inverse(xyz_to_srgb());
  return m;
}

}  // namespace alta::color
