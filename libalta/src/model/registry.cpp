// Every component alta knows, by name. Components are header-only templates
// in components/; adding one means including it here and listing it below.
#include <algorithm>

#include "alta/model/component.h"
#include "model/components/beckmann.h"
#include "model/components/lambert.h"
#include "util/text.h"

namespace alta::model {
namespace {

const std::vector<const Component*>& registry() {
  static const Lambert lambert;
  static const Beckmann beckmann;
  static const std::vector<const Component*> all = [] {
    std::vector<const Component*> v{&lambert, &beckmann};
    std::sort(v.begin(), v.end(),
              [](const Component* a, const Component* b) { return a->info().name < b->info().name; });
    return v;
  }();
  return all;
}

}  // namespace

const Component* find_component(const std::string& name) {
  for (const Component* c : registry())
    if (util::iequals(c->info().name, name)) return c;
  return nullptr;
}

std::vector<const Component*> all_components() { return registry(); }

}  // namespace alta::model
