// Instances of the components of disney.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/disney.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> disney_components() {
  static const Disney disney;
  return {&disney};
}

}  // namespace alta::model::registered
