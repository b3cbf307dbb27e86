// Instances of the components of blinn.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/blinn.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> blinn_components() {
  static const Blinn blinn;
  static const BlinnPhongNormalized blinn_phong_normalized;
  return {&blinn, &blinn_phong_normalized};
}

}  // namespace alta::model::registered
