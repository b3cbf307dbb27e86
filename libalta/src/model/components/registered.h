// The component families, each instantiated in its own translation unit
// (components/<family>.cpp); registry.cpp gathers them.
#pragma once

#include <vector>

#include "alta/model/component.h"

namespace alta::model::registered {

std::vector<const Component*> lambert_components();
std::vector<const Component*> beckmann_components();
std::vector<const Component*> blinn_components();
std::vector<const Component*> lafortune_components();
std::vector<const Component*> ward_components();
std::vector<const Component*> ggx_components();
std::vector<const Component*> cook_torrance_components();
std::vector<const Component*> abc_components();
std::vector<const Component*> sgd_components();
std::vector<const Component*> ashikhmin_shirley_components();
std::vector<const Component*> disney_components();
std::vector<const Component*> retro_components();
std::vector<const Component*> fresnel_components();
std::vector<const Component*> shadowing_components();

}  // namespace alta::model::registered
