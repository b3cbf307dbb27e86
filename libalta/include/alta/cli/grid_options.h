// The options that describe a grid of positions (--grid NAME, --resolution,
// --min, --max, --cells), as alta-eval, alta-read-rgl and alta-interpolate
// take them: one table of flags and one reading of them, so that the
// tools agree. What the grid is (filter::grid_spec) is decided above cli;
// this holds the flags' values as numbers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "CLI/CLI.hpp"

namespace alta::cli {

struct GridOptions {
  std::string grid, resolution, min, max;
  bool cells = false;

  // Adds the five flags; `instead` says what the grid replaces ("Evaluate
  // on a grid instead of a stream").
  void add_to(CLI::App& app, std::string_view instead);
  // Whether --grid was given; throws UsageError when another of the flags
  // was given without it.
  bool wanted() const;
  // The flags' lists as numbers (empty when not given); UsageError naming
  // the flag for one that is not a list of numbers.
  std::vector<int> resolution_list() const;
  std::vector<double> min_list() const;
  std::vector<double> max_list() const;
};

}  // namespace alta::cli
