// Instances of the components of lafortune.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/lafortune.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> lafortune_components() {
  static const Lafortune lafortune;
  static const LafortuneAniso lafortune_aniso;
  return {&lafortune, &lafortune_aniso};
}

}  // namespace alta::model::registered
