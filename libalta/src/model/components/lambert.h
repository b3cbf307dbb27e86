// lambert: the diffuse lobe kd / pi.
#pragma once

#include <numbers>

#include "alta/model/component.h"

namespace alta::model {

struct Lambert : ComponentOf<Lambert> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "lambert",
        ComponentKind::kLobe,
        {{"kd", 0.5, 0.0, std::numeric_limits<double>::infinity(), true, "diffuse albedo"}},
        "kd / pi",
        /*scaled_by_first=*/true};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry&) {
    return p[0] * (1.0 / std::numbers::pi);
  }
};

}  // namespace alta::model
