#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "alta/error.h"
#include "alta/io/sample_grid.h"

namespace alta::io {
namespace {

using P = param::Parametrization;
using ::testing::HasSubstr;

// The message of the DataError f throws.
std::string data_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no DataError)";
}

// The coordinates of every (column, row) pair of xs x ys, row by row.
std::vector<double> product(const std::vector<double>& xs, const std::vector<double>& ys) {
  std::vector<double> c;
  for (double y : ys)
    for (double x : xs) {
      c.push_back(x);
      c.push_back(y);
    }
  return c;
}

// MERL's theta_h bins: the bin of theta_h is sqrt(theta_h / (pi/2)) * 90,
// so that bin k's centre is at ((k + 0.5) / 90)^2 * pi/2.
std::vector<double> merl_theta_h() {
  std::vector<double> v;
  for (int k = 0; k < 90; ++k) v.push_back(std::pow((k + 0.5) / 90, 2) * std::numbers::pi / 2);
  return v;
}

std::vector<double> uniform(int n, double lo, double hi) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back((k + 0.5) * (hi - lo) / n + lo);
  return v;
}

TEST(SampleGrid, AltaLayoutWhenTheSamplesSpanIt) {
  const auto g = place_on_grid(P::kStark2d, product(uniform(8, 0, 1), uniform(4, 0, 1)), "x");
  EXPECT_EQ(g.kind, GridKind::kAltaLayout);
  EXPECT_EQ(g.layout, default_image_layout(P::kStark2d, 8, 4));
  EXPECT_FALSE(g.axes_recorded);
  EXPECT_EQ(g.empty, 0u);
  EXPECT_EQ(g.owner_of(0, 0), 1u);
  EXPECT_EQ(g.owner_of(7, 3), 32u);
  EXPECT_EQ(describe_grid(g), "ALTA's layout of STARK_2D");
}

TEST(SampleGrid, OwnLatticeOfPartOfTheRange) {
  const auto g = place_on_grid(P::kStark2d, product({0.2, 0.3, 0.4}, {0.5, 0.7}), "x");
  EXPECT_EQ(g.kind, GridKind::kRegular);
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_NEAR(g.layout.min[0], 0.15, 1e-15);
  EXPECT_NEAR(g.layout.max[1], 0.8, 1e-15);
  EXPECT_EQ(g.columns[1], 0.3);
  EXPECT_EQ(g.rows[1], 0.7);
}

TEST(SampleGrid, MerlThetaHBinsMakeARectilinearGrid) {
  const auto th = merl_theta_h();
  const auto td = uniform(90, 0, std::numbers::pi / 2);
  const auto g = place_on_grid(P::kRusinThTd, product(th, td), "x");
  EXPECT_EQ(g.kind, GridKind::kRectilinear);
  EXPECT_EQ(g.width(), 90);
  EXPECT_EQ(g.height(), 90);
  EXPECT_TRUE(g.axes_recorded);
  EXPECT_EQ(g.columns, th);  // to the bit: an image records them
  EXPECT_EQ(g.rows, td);
  EXPECT_EQ(g.empty, 0u);
  // Edges half a gap beyond the first and last columns.
  EXPECT_DOUBLE_EQ(g.layout.min[0], th[0] - (th[1] - th[0]) / 2);
  EXPECT_DOUBLE_EQ(g.layout.max[0], th[89] + (th[89] - th[88]) / 2);
  EXPECT_EQ(g.owner_of(5, 7), 7u * 90 + 5 + 1);
  EXPECT_EQ(describe_grid(g), "the samples' rectilinear grid");
}

TEST(SampleGrid, RectilinearGridWithMissingCells) {
  // Cells missing here and there, as MERL's below-the-horizon ones.
  auto c = product({0.01, 0.04, 0.09, 0.16}, {0.1, 0.2, 0.3});
  c.erase(c.begin() + 2, c.begin() + 4);  // the second sample
  const auto g = place_on_grid(P::kRusinThTd, c, "x");
  EXPECT_EQ(g.kind, GridKind::kRectilinear);
  EXPECT_EQ(g.empty, 1u);
  EXPECT_EQ(g.owner_of(1, 0), 0u);
  EXPECT_EQ(g.owner_of(2, 0), 2u);
}

TEST(SampleGrid, OneRowOfUnevenColumns) {
  const auto g = place_on_grid(P::kRusinThTd, product({0.01, 0.04, 0.09}, {0.5}), "x");
  EXPECT_EQ(g.kind, GridKind::kRectilinear);
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 1);
}

TEST(SampleGrid, OneSampleOffARegularLatticeIsRefusedAsSuch) {
  auto c = product(uniform(10, 0, 1), uniform(10, 0, 1));
  c[2 * 34] = 0.47;  // between the centres 0.45 and 0.55
  const std::string m = data_error([&] { place_on_grid(P::kStark2d, c, "cannot write it"); });
  EXPECT_THAT(m, HasSubstr("cannot write it: sample 35 (at 0.47, 0.35) is not on the grid of the "
                           "others (10 x 10 pixels from 0.05"));
  EXPECT_THAT(m, HasSubstr("its x0 lies 0.2 of a pixel from the nearest centre"));
}

TEST(SampleGrid, TwoSamplesOnOnePixel) {
  auto c = product({0.01, 0.04, 0.09}, {0.1, 0.2});
  c.push_back(0.04);
  c.push_back(0.2);
  EXPECT_THAT(data_error([&] { place_on_grid(P::kRusinThTd, c, "w"); }),
              HasSubstr("w: sample 5 (at 0.04, 0.2) and sample 7 (at 0.04, 0.2) are on "
                        "the same pixel (1, 1) of the 3 x 2 image"));
}

TEST(SampleGrid, ScatteredSamplesAreOnNoGrid) {
  // Every value distinct: no lattice, and a rectilinear grid of one
  // sample per column and row.
  const std::vector<double> c = {0.1, 0.2, 0.13, 0.29, 0.31, 0.05};
  EXPECT_THAT(data_error([&] { place_on_grid(P::kRusinThTd, c, "w"); }),
              HasSubstr("is not on the grid of the others"));
}

TEST(SampleGrid, ValuesWithinRoundingAreOneColumn) {
  auto c = product({0.01, 0.04, 0.09}, {0.1, 0.2});
  c[2 * 4] = std::nextafter(0.04, 1.0);  // column 1 of row 1, an ulp off
  const auto g = place_on_grid(P::kRusinThTd, c, "x");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.moved, 1u);
}

TEST(SampleGrid, NoSample) {
  EXPECT_THAT(data_error([&] { place_on_grid(P::kRusinThTd, {}, "w"); }),
              HasSubstr("w: the dataset holds no sample"));
}

}  // namespace
}  // namespace alta::io
