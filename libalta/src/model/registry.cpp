// Every component alta knows, by name. Components are header-only templates
// in components/, each family instantiated in its own components/<family>.cpp;
// adding a family means adding its function to registered.h and below.
#include <algorithm>

#include "alta/model/component.h"
#include "model/components/registered.h"
#include "util/text.h"

namespace alta::model {
namespace {

const std::vector<const Component*>& registry() {
  static const std::vector<const Component*> all = [] {
    std::vector<const Component*> v;
    for (auto family : {&registered::lambert_components, &registered::beckmann_components,
                        &registered::blinn_components, &registered::lafortune_components,
                        &registered::ward_components, &registered::ggx_components,
                        &registered::cook_torrance_components, &registered::abc_components,
                        &registered::sgd_components, &registered::ashikhmin_shirley_components,
                        &registered::disney_components, &registered::retro_components,
                        &registered::fresnel_components, &registered::shadowing_components}) {
      auto members = family();
      v.insert(v.end(), members.begin(), members.end());
    }
    std::sort(v.begin(), v.end(), [](const Component* a, const Component* b) {
      return a->info().name < b->info().name;
    });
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
