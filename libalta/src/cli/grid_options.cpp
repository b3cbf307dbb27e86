#include "alta/cli/grid_options.h"

#include "alta/cli/tool.h"
#include "alta/error.h"

namespace alta::cli {

void GridOptions::add_to(CLI::App& app, std::string_view instead) {
  app.add_option("--grid", grid,
                 std::string(instead) +
                     ": 'merl' (MERL's bins above the horizon, for alta-write-merl) or a "
                     "parametrization name")
      ->type_name("NAME");
  app.add_option("--resolution", resolution, "Grid points per coordinate, e.g. 90,90")
      ->type_name("N,...");
  app.add_option("--min", min, "Grid's first point")->type_name("X,...");
  app.add_option("--max", max, "Grid's last point")->type_name("X,...");
  app.add_flag("--cells", cells,
               "--min and --max are the edges of the grid's cells, each point the centre of "
               "its cell (the default of 2-D grids without --min and --max: an image's "
               "pixels)");
}

bool GridOptions::wanted() const {
  if (!grid.empty()) return true;
  if (!resolution.empty() || !min.empty() || !max.empty() || cells)
    throw UsageError("--resolution, --min, --max and --cells describe a --grid");
  return false;
}

std::vector<int> GridOptions::resolution_list() const {
  std::vector<int> out;
  if (!resolution.empty())
    for (double r : parse_number_list("--resolution", resolution))
      out.push_back(static_cast<int>(r));
  return out;
}

std::vector<double> GridOptions::min_list() const {
  return min.empty() ? std::vector<double>{} : parse_number_list("--min", min);
}

std::vector<double> GridOptions::max_list() const {
  return max.empty() ? std::vector<double>{} : parse_number_list("--max", max);
}

}  // namespace alta::cli
