// Instances of the components of lambert.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/lambert.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> lambert_components() {
  static const Lambert lambert;
  return {&lambert};
}

}  // namespace alta::model::registered
