// Instances of the components of fresnel.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/fresnel.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> fresnel_components() {
  static const Schlick schlick;
  static const Fresnel fresnel;
  return {&schlick, &fresnel};
}

}  // namespace alta::model::registered
