// Instances of the components of sgd.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/sgd.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> sgd_components() {
  static const Sgd sgd;
  return {&sgd};
}

}  // namespace alta::model::registered
