// Instances of the components of cook_torrance.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/cook_torrance.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> cook_torrance_components() {
  static const CookTorrance cook_torrance;
  return {&cook_torrance};
}

}  // namespace alta::model::registered
