// Instances of the components of shadowing.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/shadowing.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> shadowing_components() {
  static const SmithBeckmann smith_beckmann;
  static const SmithGgx smith_ggx;
  static const Walter walter;
  static const VCavity v_cavity;
  return {&smith_beckmann, &smith_ggx, &walter, &v_cavity};
}

}  // namespace alta::model::registered
