// Figures as an aligned table of text (private): the format of
// alta-moments' and alta-albedo's output.
#pragma once

#include <string>
#include <vector>

namespace alta::stats::detail {

// Rows of cells as lines, each column as wide as its widest cell and two
// spaces apart, numbers right-aligned; the first column is left-aligned
// when `first_left` (names). No line ends in a space.
std::string aligned_table(const std::vector<std::vector<std::string>>& rows, bool first_left);

}  // namespace alta::stats::detail
