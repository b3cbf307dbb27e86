// Instances of the components of beckmann.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/beckmann.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> beckmann_components() {
  static const Beckmann beckmann;
  return {&beckmann};
}

}  // namespace alta::model::registered
