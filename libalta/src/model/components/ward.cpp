// Instances of the components of ward.h, compiled apart from the others:
// each family's templates instantiate five Jet types, which is heavy.
#include "model/components/ward.h"

#include "model/components/registered.h"

namespace alta::model::registered {

std::vector<const Component*> ward_components() {
  static const Ward ward;
  static const WardIso ward_iso;
  static const WardDuer ward_duer;
  static const WardDuerIso ward_duer_iso;
  return {&ward, &ward_iso, &ward_duer, &ward_duer_iso};
}

}  // namespace alta::model::registered
