// Masking and shadowing factors, functions of the directions and the half
// vector h. The Smith factors are the separable (uncorrelated) form G1(L)
// G1(V), each with its own roughness alpha (shared by default), which may
// be made the same as the lobe's only by fitting them together:
//   smith-beckmann  exact: G1 = 2 / (1 + erf(a) + exp(-a^2) / (a sqrt(pi))),
//                   a = 1 / (alpha tan th), th the direction's angle to the normal;
//   smith-ggx       exact: G1 = 2 / (1 + sqrt(1 + alpha^2 tan^2 th));
//   walter          Walter et al. 2007's rational approximation of smith-beckmann:
//                   G1 = (3.535 a + 2.181 a^2) / (1 + 2.276 a + 2.577 a^2) for a < 1.6,
//                   else 1;
//   v-cavity        Cook and Torrance 1982's V-cavity term, without parameters:
//                   min(1, 2 cos_h cos_o / v.h, 2 cos_h cos_i / v.h).
// G1 is 1 along the normal (tan th = 0) and 0 at or below the horizon.
#pragma once

#include "model/components/common.h"
#include "model/components/cook_torrance.h"

namespace alta::model {

namespace detail {

// tan th of a direction of cosine c > 0, or 0 within rounding of the normal.
inline double tan_of_cos(double c) {
  const double s2 = 1.0 - c * c;
  return s2 > 0 ? std::sqrt(s2) / c : 0.0;
}

template <class T>
inline T smith_beckmann_g1(const T& alpha, double c) {
  using std::erf;
  using std::exp;
  if (!(c > 0)) return T(0.0);
  const double t = tan_of_cos(c);
  if (!(t > 0)) return T(1.0);
  const T a = (1.0 / t) * recip(alpha);
  return 2.0 * recip(1.0 + erf(a) + exp(-a * a) * recip(a * std::sqrt(kPi)));
}

template <class T>
inline T smith_ggx_g1(const T& alpha, double c) {
  using std::sqrt;
  if (!(c > 0)) return T(0.0);
  const double t = tan_of_cos(c);
  return 2.0 * recip(1.0 + sqrt(1.0 + alpha * alpha * (t * t)));
}

template <class T>
inline T walter_g1(const T& alpha, double c) {
  if (!(c > 0)) return T(0.0);
  const double t = tan_of_cos(c);
  if (!(t > 0)) return T(1.0);
  const T a = (1.0 / t) * recip(alpha);
  if (!(a < 1.6)) return T(1.0);
  return (3.535 * a + 2.181 * a * a) * recip(1.0 + 2.276 * a + 2.577 * a * a);
}

}  // namespace detail

struct SmithBeckmann : ComponentOf<SmithBeckmann> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "smith-beckmann",
        ComponentKind::kFactor,
        {{"alpha", 0.3, 1e-4, 10.0, false, "Beckmann roughness of the shadowing",
          detail::kRoughnessScan}},
        "G1(L) G1(V), G1 = 2 / (1 + erf(a) + exp(-a^2) / (a sqrt(pi))), a = 1 / (alpha tan th)"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    return detail::smith_beckmann_g1(p[0], g.cos_i) * detail::smith_beckmann_g1(p[0], g.cos_o);
  }
};

struct SmithGgx : ComponentOf<SmithGgx> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{"smith-ggx",
                                    ComponentKind::kFactor,
                                    {{"alpha", 0.3, 1e-4, 10.0, false,
                                      "GGX roughness of the shadowing", detail::kRoughnessScan}},
                                    "G1(L) G1(V), G1 = 2 / (1 + sqrt(1 + alpha^2 tan^2 th))"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    return detail::smith_ggx_g1(p[0], g.cos_i) * detail::smith_ggx_g1(p[0], g.cos_o);
  }
};

struct Walter : ComponentOf<Walter> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "walter",
        ComponentKind::kFactor,
        {{"alpha", 0.3, 1e-4, 10.0, false, "Beckmann roughness of the shadowing",
          detail::kRoughnessScan}},
        "G1(L) G1(V), G1 = (3.535 a + 2.181 a^2) / (1 + 2.276 a + 2.577 a^2) for a < 1.6, else "
        "1, a = 1 / (alpha tan th)"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    return detail::walter_g1(p[0], g.cos_i) * detail::walter_g1(p[0], g.cos_o);
  }
};

struct VCavity : ComponentOf<VCavity> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "v-cavity", ComponentKind::kFactor, {}, "min(1, 2 cos_h cos_o / v.h, 2 cos_h cos_i / v.h)"};
    return info;
  }
  template <class T>
  static T evaluate(const T*, const Geometry& g) {
    if (!(g.cos_i > 0 && g.cos_o > 0)) return T(0.0);
    return T(detail::v_cavity(g));
  }
};

}  // namespace alta::model
