// Colour maps: a position in [0, 1] as a colour, for one channel of data.
//
// viridis and magma are matplotlib's perceptually uniform sequential maps
// (van der Walt and Smith, 2015), 256 colours each, published as tables:
// position t takes entry floor(256 t) (the last for t = 1), as
// matplotlib's ListedColormap does, each entry's three components rounded
// to 8 bits. viridis runs from #440154 (dark purple) to #fde725 (yellow),
// magma from #000004 (black) to #fcfdbf (pale yellow). diverging is
// Moreland's cool-to-warm map ("Diverging Color Maps for Scientific
// Visualization", ISVC 2009), computed from its definition at t itself:
// from blue (59, 76, 192) through a neutral grey at t = 0.5 (CIELAB
// lightness 88, a* = b* = 0: sRGB (221, 221, 221)) to red (180, 4, 38), by
// interpolation in Moreland's Msh coordinates of CIELAB (D65 white), for
// data of either sign with 0 at the middle.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "alta/image/raster.h"

namespace alta::image {

enum class ColorMap { kViridis, kMagma, kDiverging };

std::string_view name(ColorMap map);  // "viridis", "magma", "diverging"
std::vector<std::string_view> color_map_names();
std::optional<ColorMap> parse_color_map(std::string_view name);
// Whether the map is meant for data of either sign, its middle at 0.
inline bool is_diverging(ColorMap map) { return map == ColorMap::kDiverging; }

// The colour at position t, clamped to [0, 1] (NaN gives 0); opaque.
Rgba8 map_color(ColorMap map, double t);

}  // namespace alta::image
