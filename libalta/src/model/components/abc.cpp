// Instances of the components of abc.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/abc.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> abc_components() {
  static const Abc abc;
  return {&abc};
}

}  // namespace alta::model::registered
