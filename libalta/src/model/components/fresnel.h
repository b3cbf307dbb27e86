// Fresnel factors, functions of v.h = l.h:
//   schlick  Schlick 1994's approximation, f0 + (1 - f0) (1 - v.h)^5
//            (ALTA's nonlinear_fresnel_schlick), f0 per channel;
//   fresnel  the unpolarized reflectance of a dielectric of relative index
//            of refraction eta (Cook and Torrance 1982's form):
//            g = sqrt(eta^2 + c^2 - 1), c = v.h,
//            F = (g - c)^2 / (2 (g + c)^2) (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2),
//            which is ((eta - 1) / (eta + 1))^2 at normal incidence.
#pragma once

#include "model/components/common.h"

namespace alta::model {

struct Schlick : ComponentOf<Schlick> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "schlick",
        ComponentKind::kFactor,
        {{"f0", 0.5, 0.0, 1.0, true, "reflectance at normal incidence"}},
        "f0 + (1 - f0) (1 - v.h)^5"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    return p[0] + (1.0 - p[0]) * detail::schlick_weight(g.v_dot_h);
  }
};

struct Fresnel : ComponentOf<Fresnel> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "fresnel",
        ComponentKind::kFactor,
        {{"eta", 1.5, 1.0, 100.0, false, "relative index of refraction", {1.05, 4.0, true}}},
        "(g - c)^2 / (2 (g + c)^2) (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2), c = v.h, "
        "g = sqrt(eta^2 + c^2 - 1)"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    return detail::fresnel_dielectric(p[0], std::clamp(g.v_dot_h, 0.0, 1.0));
  }
};

}  // namespace alta::model
