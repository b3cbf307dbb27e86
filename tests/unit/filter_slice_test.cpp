// alta-slice's planes (filter/slice.h): every plane gives back a 2-D
// dataset's own coordinates from the pairs they stand for, and the
// filter's choices of samples, names and messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/filter/slice.h"
#include "alta/stream/sink.h"

namespace alta::filter {
namespace {

using param::Parametrization;
constexpr double kPi = std::numbers::pi;

// A point inside the range of a 2-D parametrization, from (u, v) in (0, 1)².
void inside(Parametrization p, double u, double v, double* x) {
  switch (p) {
    case Parametrization::kIsotropicTdPd:
      x[0] = u * kPi / 2;
      x[1] = (2 * v - 1) * kPi * 0.95;
      return;
    case Parametrization::kStark2d:
    case Parametrization::kNeumann2d:
      // In the quarter disk, and for NEUMANN_2D with |H~p ± B~p| <= 1.
      x[0] = 0.45 * u;
      x[1] = 0.45 * v;
      return;
    case Parametrization::kIsotropicTvProjDphi: {
      const double r = 0.95 * u * kPi / 2, a = (2 * v - 1) * kPi * 0.95;
      x[0] = r * std::cos(a);
      x[1] = r * std::sin(a);
      return;
    }
    default:  // RUSIN_TH_TD, ISOTROPIC_TV_TL
      x[0] = u * kPi / 2;
      x[1] = v * kPi / 2;
  }
}

TEST(Slice, EveryPlaneGivesBackTheCoordinatesOfThePairsItStandsFor) {
  for (const SlicePlane& plane : slice_planes()) {
    SCOPED_TRACE(std::string(param::name(plane.source)) + " -> " +
                 std::string(param::name(plane.target)));
    // 2-D coordinates, their pairs, and those pairs in the source.
    std::vector<double> flat;
    for (int i = 1; i < 8; ++i)
      for (int j = 1; j < 8; ++j) {
        double x[2];
        inside(plane.target, i / 8.0, j / 8.0, x);
        flat.insert(flat.end(), x, x + 2);
      }
    const std::size_t n = flat.size() / 2;
    const std::size_t dim = static_cast<std::size_t>(param::dimension(plane.source));
    std::vector<double> pairs(n * 6), source(n * dim), values(n, 1.0);
    param::to_cartesian(plane.target, flat.data(), n, pairs.data());
    param::from_cartesian(plane.source, pairs.data(), n, source.data());
    stream::Header h;
    h.parametrization = plane.source;
    h.dim_in = static_cast<int>(dim);
    h.dim_out = 1;
    stream::SampleCollector out;
    SliceFilter slice({plane.source, plane.fixed, plane.canonical, 1e-9}, out);
    EXPECT_EQ(slice.note(), "");
    slice.begin(h);
    slice.append({n, h.dim_in, 1, source, values, {}, {}});
    slice.finish();
    ASSERT_EQ(out.datasets().size(), 1u);
    const auto& got = out.datasets()[0];
    EXPECT_EQ(got.header.parametrization, plane.target);
    EXPECT_EQ(got.header.dim_in, 2);
    ASSERT_EQ(got.samples.size(), n) << "dropped " << slice.dropped();
    for (std::size_t k = 0; k < 2 * n; ++k)
      EXPECT_NEAR(got.samples.inputs()[k], flat[k], 1e-12) << "coordinate " << k;
  }
}

stream::Header rusin_header() {
  stream::Header h;
  h.parametrization = Parametrization::kRusinThTdPd;
  h.dim_in = 3;
  h.dim_out = 1;
  h.confidence = stream::Confidence::kAsymmetric;
  return h;
}

TEST(Slice, KeepsTheSamplesWithinTheToleranceAzimuthsModuloATurn) {
  const double deg = kPi / 180;
  // phi_d of 90, 90 + 1e-7, 90 + 1e-5 degrees' worth of radians, -270, 91.
  const std::vector<double> in = {0.1, 0.2, 90 * deg,        0.3, 0.4, 90 * deg + 1e-7,
                                  0.5, 0.6, 90 * deg + 1e-5, 0.7, 0.8, -270 * deg,
                                  0.9, 1.0, 91 * deg};
  const std::vector<double> val = {1, 2, 3, 4, 5}, lo = {0, 1, 2, 3, 4}, up = {2, 3, 4, 5, 6};
  stream::SampleCollector out;
  SliceFilter slice({Parametrization::kRusinThTdPd, {2}, {90 * deg}, 1e-6}, out);
  slice.begin(rusin_header());
  slice.append({5, 3, 1, in, val, lo, up});
  slice.finish();
  EXPECT_EQ(slice.kept(), 3u);
  EXPECT_EQ(slice.dropped(), 2u);
  const auto& d = out.datasets().at(0);
  EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{0.1, 0.2, 0.3, 0.4, 0.7, 0.8}));
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{1, 2, 4}));
  EXPECT_EQ(d.samples.lower(), (alta::stream::SampleArray{0, 1, 3}));
  EXPECT_EQ(d.samples.upper(), (alta::stream::SampleArray{2, 3, 5}));
  ASSERT_FALSE(d.header.metadata.empty());
  EXPECT_EQ(d.header.metadata.back().key, "SLICE");
  EXPECT_EQ(d.header.metadata.back().value, "RUSIN_TH_TD_PD phi_d=90deg");
}

TEST(Slice, SaysWhenTheSliceIsNotOfThePairsItsParametrizationMeans) {
  stream::SampleCollector out;
  SliceFilter at30({Parametrization::kRusinThTdPd, {2}, {kPi / 6}, 1e-6}, out);
  EXPECT_EQ(at30.note(),
            "RUSIN_TH_TD stands for pairs at phi_d=90deg, not phi_d=30deg: converted to "
            "directions (alta-reparam, alta-eval of a model), the slice's samples are not the "
            "pairs they were measured at");
  SliceFilter at_minus_270({Parametrization::kRusinThTdPd, {2}, {-1.5 * kPi}, 1e-6}, out);
  EXPECT_EQ(at_minus_270.note(), "");
}

std::string refusal(const SliceOptions& o) {
  stream::SampleCollector out;
  try {
    SliceFilter slice(o, out);
    slice.begin(rusin_header());
    const std::vector<double> in = {0.1, 0.2, 0.5, 0.3, 0.4, 1.5}, v = {1, 2};
    slice.append({2, 3, 1, in, v, v, v});
    slice.finish();
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Slice, AnEmptyPlaneSaysWhereTheDataIs) {
  EXPECT_EQ(refusal({Parametrization::kRusinThTdPd, {2}, {kPi / 2}, 1e-6}),
            "no sample lies on the plane phi_d=90deg (within tolerance 1e-06): in the data, "
            "phi_d ranges from 0.5rad to 1.5rad");
  EXPECT_EQ(refusal({Parametrization::kRusinThTdPd, {1}, {0}, 1e-6}).substr(0, 36),
            "no 2-D parametrization is left when ");
}

TEST(Slice, ParsesAnglesWithTheirUnitOnly) {
  using param::CoordinateKind;
  EXPECT_DOUBLE_EQ(parse_coordinate_value("90deg", CoordinateKind::kAzimuth, "x"), kPi / 2);
  EXPECT_EQ(parse_coordinate_value("90deg", CoordinateKind::kAzimuth, "x"), 90 * (kPi / 180));
  EXPECT_EQ(parse_coordinate_value("1.25rad", CoordinateKind::kAngle, "x"), 1.25);
  EXPECT_EQ(parse_coordinate_value("0.25", CoordinateKind::kNumber, "x"), 0.25);
  EXPECT_THROW(parse_coordinate_value("90", CoordinateKind::kAzimuth, "x"), UsageError);
  EXPECT_THROW(parse_coordinate_value("0.25deg", CoordinateKind::kNumber, "x"), UsageError);
  EXPECT_THROW(parse_coordinate_value("deg", CoordinateKind::kAngle, "x"), UsageError);
  EXPECT_THROW(parse_coordinate_value("nandeg", CoordinateKind::kAngle, "x"), UsageError);
  EXPECT_EQ(format_coordinate_value(kPi / 2, CoordinateKind::kAzimuth), "90deg");
  EXPECT_EQ(format_coordinate_value(0.5, CoordinateKind::kAngle), "0.5rad");
  EXPECT_EQ(format_coordinate_value(0.5, CoordinateKind::kNumber), "0.5");
}

TEST(Slice, EveryParametrizationNamesItsCoordinates) {
  for (auto p : param::all_parametrizations()) {
    const auto c = param::coordinates(p);
    EXPECT_EQ(static_cast<int>(c.size()), param::dimension(p)) << param::name(p);
    for (std::size_t k = 0; k < c.size(); ++k)
      EXPECT_EQ(param::find_coordinate(p, c[k].name), static_cast<int>(k)) << c[k].name;
  }
  EXPECT_EQ(param::find_coordinate(Parametrization::kRusinThTdPd, "PHI_D"), 2);
  EXPECT_EQ(param::coordinates(Parametrization::kRusinThTdPd)[2].kind,
            param::CoordinateKind::kAzimuth);
  EXPECT_EQ(param::coordinates(Parametrization::kStark3d)[0].kind, param::CoordinateKind::kNumber);
}

}  // namespace
}  // namespace alta::filter
