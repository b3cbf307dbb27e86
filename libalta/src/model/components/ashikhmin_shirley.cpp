// Instances of the components of ashikhmin_shirley.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/ashikhmin_shirley.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> ashikhmin_shirley_components() {
  static const AshikhminShirley ashikhmin_shirley;
  static const AshikhminShirleyAniso ashikhmin_shirley_aniso;
  return {&ashikhmin_shirley, &ashikhmin_shirley_aniso};
}

}  // namespace alta::model::registered
