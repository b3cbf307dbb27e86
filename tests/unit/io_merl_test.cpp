#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "alta/error.h"
#include "alta/filter/reparametrize.h"
#include "alta/io/merl.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

using stream::SampleCollector;
using test::TempFile;

// A full-size MERL file whose raw numbers encode their cell, with negative
// cells wherever (i + j + k) % 7 == 0.
std::string make_merl(std::size_t* valid_cells) {
  std::string bytes(kMerlFileBytes, '\0');
  const std::int32_t dims[3] = {90, 90, 180};
  std::memcpy(bytes.data(), dims, 12);
  // The planes start at byte 12, not aligned for doubles: fill a copy.
  std::vector<double> planes(3 * kMerlCells);
  *valid_cells = 0;
  for (int i = 0; i < 90; ++i)
    for (int j = 0; j < 90; ++j)
      for (int k = 0; k < 180; ++k) {
        const std::size_t cell = static_cast<std::size_t>(k + 180 * j + 16200 * i);
        // At theta_d = 0 every phi_d names the same pair of directions, so
        // those cells share one value, as a physical BRDF would.
        const int kk = j == 0 ? 0 : k;
        const bool invalid = (i + j + kk) % 7 == 0;
        for (int c = 0; c < 3; ++c)
          planes[c * kMerlCells + cell] =
              invalid ? -1.0 : 0.001 * (i + 1) * (c + 1) + j * 1e-5 + kk * 1e-7;
        *valid_cells += !invalid;
      }
  std::memcpy(bytes.data() + 12, planes.data(), planes.size() * sizeof(double));
  return bytes;
}

TEST(Merl, ReadsLowerEdgePositionsAndScaledValues) {
  TempFile f("m.binary");
  std::size_t valid = 0;
  f.write(make_merl(&valid));
  SampleCollector c;
  auto summary = read_merl(f.path(), c);
  EXPECT_EQ(summary.cells, kMerlCells);
  EXPECT_EQ(summary.kept, valid);
  EXPECT_EQ(summary.dropped_negative, kMerlCells - valid);
  const auto& d = c.datasets().at(0);
  EXPECT_EQ(d.header.parametrization, param::Parametrization::kRusinThTdPd);
  ASSERT_EQ(d.samples.size(), valid);
  // The first kept cell is (0, 1, 0): the whole theta_d = 0 row of
  // theta_h bin 0 is invalid.
  EXPECT_EQ(d.samples.inputs()[0], 0.0);
  EXPECT_DOUBLE_EQ(d.samples.inputs()[1], M_PI / 180);
  EXPECT_EQ(d.samples.inputs()[2], 0.0);
  EXPECT_DOUBLE_EQ(d.samples.values()[0], (0.001 + 1e-5) / 1500);
  EXPECT_DOUBLE_EQ(d.samples.values()[1], (0.002 + 1e-5) * 1.15 / 1500);
  EXPECT_DOUBLE_EQ(d.samples.values()[2], (0.003 + 1e-5) * 1.66 / 1500);
  double pos[3];
  merl_bin_position(89, 45, 179, pos);
  EXPECT_DOUBLE_EQ(pos[0], (89.0 / 90) * (89.0 / 90) * M_PI / 2);
  EXPECT_DOUBLE_EQ(pos[1], 45 * M_PI / 180);
}

std::string write_merl(const SampleCollector::Dataset& d, MerlWriteSummary* s = nullptr) {
  TempFile out("out.binary");
  int fd = out.open_for_writing();
  MerlWriter w(fd, out.path());
  w.begin(d.header);
  w.append(d.samples.view());
  w.finish();
  w.write();
  ::close(fd);
  if (s) *s = w.summary();
  return out.read();
}

// Reading both files gives the same values, cell for cell, and every raw
// number is within a few ulps: scaling by 1.15/1500 maps some neighbouring
// doubles to one value, so the raw number cannot always be recovered.
// With skip_degenerate, the theta_d = 0 cells other than phi_d = 0 are not
// compared: a direction pair at theta_d = 0 names no phi_d and goes to 0.
void expect_same_values(const std::string& got, const std::string& want,
                        bool skip_degenerate = false) {
  ASSERT_EQ(got.substr(0, 12), want.substr(0, 12));
  std::vector<double> g(3 * kMerlCells), w(3 * kMerlCells);
  std::memcpy(g.data(), got.data() + 12, g.size() * sizeof(double));
  std::memcpy(w.data(), want.data() + 12, w.size() * sizeof(double));
  std::size_t differing_values = 0, far_raw = 0;
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t cell = 0; cell < kMerlCells; ++cell) {
      const std::size_t j = cell % 16200 / 180, k = cell % 180;
      if (skip_degenerate && j == 0 && k != 0) continue;
      const double a = g[c * kMerlCells + cell], b = w[c * kMerlCells + cell];
      if (a * kMerlScale[c] != b * kMerlScale[c]) ++differing_values;
      if (std::abs(a - b) > 8 * std::abs(b) * std::numeric_limits<double>::epsilon()) ++far_raw;
    }
  EXPECT_EQ(differing_values, 0u);
  EXPECT_EQ(far_raw, 0u);
}

TEST(Merl, ReadThenWriteGivesTheSameValues) {
  TempFile f("m.binary");
  std::size_t valid = 0;
  const std::string original = make_merl(&valid);
  f.write(original);
  SampleCollector c;
  read_merl(f.path(), c);
  MerlWriteSummary s;
  const std::string back = write_merl(c.datasets().at(0), &s);
  EXPECT_EQ(s.cells_filled, valid);
  EXPECT_EQ(s.duplicates, 0u);
  EXPECT_EQ(s.off_grid, 0u);
  ASSERT_EQ(back.size(), original.size());
  expect_same_values(back, original);
}

TEST(Merl, WriterConvertsOtherParametrizations) {
  TempFile f("m.binary");
  std::size_t valid = 0;
  const std::string original = make_merl(&valid);
  f.write(original);
  SampleCollector cart;
  filter::Reparametrizer to_cartesian(param::Parametrization::kCartesian, cart);
  read_merl(f.path(), to_cartesian);
  MerlWriteSummary s;
  const std::string back = write_merl(cart.datasets().at(0), &s);
  EXPECT_EQ(s.off_grid, 0u);
  // The valid cells at theta_d = 0 beyond the first of each theta_h bin.
  std::size_t degenerate = 0;
  for (int i = 0; i < 90; ++i) degenerate += i % 7 == 0 ? 0 : 179;
  EXPECT_EQ(s.duplicates, degenerate);
  expect_same_values(back, original, /*skip_degenerate=*/true);
}

TEST(Merl, RejectsWrongSizesAndNonMerlFiles) {
  TempFile f("m.binary");
  std::size_t valid = 0;
  f.write(make_merl(&valid).substr(0, 1000));
  SampleCollector c;
  try {
    read_merl(f.path(), c);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("34992012"), std::string::npos) << e.what();
  }
  f.write("#DIM 1 1\n1 1\n");
  try {
    read_merl(f.path(), c);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("ALTA text"), std::string::npos) << e.what();
  }
}

TEST(Merl, WriterRefusesWhatMerlCannotHold) {
  SampleCollector::Dataset d;
  d.header.parametrization = param::Parametrization::kRusinThTdPd;
  d.header.dim_in = 3;
  d.header.dim_out = 1;
  EXPECT_THROW(write_merl(d), DataError);
  d.header.parametrization = param::Parametrization::kUnknownInput;
  d.header.dim_out = 3;
  EXPECT_THROW(write_merl(d), DataError);
}

}  // namespace
}  // namespace alta::io
