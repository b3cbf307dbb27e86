// The numbers beside a colour bar: which values get a tick, and how each
// reads.
//
// The two ends of the scale always get one, labelled with three significant
// digits. Between them come round values: on a linear scale the multiples
// of a step of 1, 2 or 5 times a power of ten, the smallest such step that
// leaves at most max_ticks ticks in all; on a logarithmic scale the powers
// of ten, every second, fifth or tenth... of them where they are too many,
// and 2 and 5 times them too where fewer than three powers of ten are
// inside and there is room for them. A round value closer to an end (or to the previous tick) than
// min_gap, a fraction of the scale's length, is left out, so that labels
// never overlap. Labels use only the characters of font.h: "0.25", "-3",
// "1e-5", "2.5e4" (fixed notation from 0.001 up to 10000, exponents
// outside, without a '+' or leading zeros).
#pragma once

#include <string>
#include <vector>

#include "alta/image/tone_map.h"

namespace alta::image {

struct Tick {
  double value = 0;
  double position = 0;  // scale.position(value)
  std::string label;
};

// Ticks from the low end up. A scale of one value has one tick.
std::vector<Tick> choose_ticks(const Scale& scale, int max_ticks, double min_gap);

// v written with at most `significant` significant digits, as labels are.
std::string format_label(double v, int significant);

}  // namespace alta::image
