// ALTA's retro-reflection lobes (Belcour et al. 2014, for the CEA
// measurements), written with Schlick's back vector
//   K = normalize(V.x - L.x, V.y - L.y, V.z + L.z),
// the bisector of V and L's mirror image about the normal, which is the
// normal at retro-reflection (V = L):
//   retro-blinn     ks max(0, K.z)^n                   (nonlinear_function_retroblinn,
//                                                       on COS_TK = K.z)
//   retro-beckmann  ks exp((K.z^2 - 1) / (alpha^2 K.z^2)) / (4 pi alpha^2 K.z^4)
//                   (nonlinear_function_retrobeckmann as its value() evaluates it, on
//                   SCHLICK_VK; ALTA's GLSL export of it divides by cos_i cos_o as well)
//   retro-schlick   f0 + (1 - f0) (1 - K'.R)^5, a factor (nonlinear_fresnel_retroschlick):
//                   K' = normalize(L + R) and R = (-V.x, -V.y, V.z) V's mirror image, so
//                   K'.R = sqrt((1 + L.R) / 2), the cosine of half the angle between L and R.
// retro-beckmann's exponent (K.z^2 - 1) / K.z^2 is -tan^2 of K's angle to the
// normal, computed from K's components (BackVector::tan2), which keep their
// precision next to retro-reflection where 1 - K.z^2 cancels.
#pragma once

#include "model/components/common.h"

namespace alta::model {

struct RetroBlinn : ComponentOf<RetroBlinn> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "retro-blinn",
        ComponentKind::kLobe,
        {{"ks", 1.0, 0.0, detail::kInf, true, "retro-reflection albedo"},
         {"n", 10.0, 0.0, 1e6, false, "exponent", detail::kExponentScan}},
        "ks * max(0, K.z)^n, K = normalize(V.x - L.x, V.y - L.y, V.z + L.z)",
        /*scaled_by_first=*/true};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    using std::pow;
    const auto b = detail::BackVector::of(g);
    if (!(b.valid && b.k[2] > 0)) return T(0.0);
    return p[0] * pow(b.k[2], p[1]);
  }
};

struct RetroBeckmann : ComponentOf<RetroBeckmann> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "retro-beckmann",
        ComponentKind::kLobe,
        {{"ks", 0.5, 0.0, detail::kInf, true, "retro-reflection albedo"},
         {"alpha", 0.3, 1e-4, 10.0, false, "roughness", detail::kRoughnessScan}},
        "ks * exp((K.z^2 - 1) / (alpha^2 K.z^2)) / (4 pi alpha^2 K.z^4), K = normalize(V.x - "
        "L.x, V.y - L.y, V.z + L.z)",
        /*scaled_by_first=*/true};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    using std::exp;
    const auto b = detail::BackVector::of(g);
    if (!(b.valid && b.k[2] > 0)) return T(0.0);
    const double c2 = b.k[2] * b.k[2];
    const T a2 = p[1] * p[1];
    return p[0] * exp(-b.tan2() / a2) * detail::recip((4.0 * detail::kPi * c2 * c2) * a2);
  }
};

struct RetroSchlick : ComponentOf<RetroSchlick> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "retro-schlick",
        ComponentKind::kFactor,
        {{"f0", 0.5, 0.0, 1.0, true, "reflectance at retro-reflection"}},
        "f0 + (1 - f0) (1 - sqrt((1 + L.R) / 2))^5, R = (-V.x, -V.y, V.z)"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    const double lr = -g.L[0] * g.V[0] - g.L[1] * g.V[1] + g.L[2] * g.V[2];
    const double kr = std::sqrt(std::max(0.0, 0.5 * (1.0 + lr)));
    return p[0] + (1.0 - p[0]) * detail::schlick_weight(kr);
  }
};

}  // namespace alta::model
