// Instances of the components of retro.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/retro.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> retro_components() {
  static const RetroBlinn retro_blinn;
  static const RetroBeckmann retro_beckmann;
  static const RetroSchlick retro_schlick;
  return {&retro_blinn, &retro_beckmann, &retro_schlick};
}

}  // namespace alta::model::registered
