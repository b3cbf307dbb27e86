// Instances of the components of ggx.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/ggx.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> ggx_components() {
  static const Ggx ggx;
  static const GgxAniso ggx_aniso;
  return {&ggx, &ggx_aniso};
}

}  // namespace alta::model::registered
