// FitRequest and fit(): one request for both families, whose errors name
// fields (rendered with a program's names for them), and one door from a
// dataset to a fitted model with its origin.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "alta/error.h"
#include "alta/fit/fit.h"
#include "alta/fit/report.h"
#include "alta/fit/request.h"
#include "alta/param/parametrization.h"
#include "alta/stream/reader.h"
#include "alta/stream/samples.h"
#include "alta/stream/writer.h"
#include "test_util.h"

namespace alta::fit {
namespace {

// The UsageError of r.validate(), as what() and as a program with the
// flags --np, --model and --init shows it.
std::pair<std::string, std::string> refusal(const FitRequest& r) {
  try {
    r.validate();
  } catch (const UsageError& e) {
    return {e.what(), e.message({{"numerator_terms", "--np"}, {"model", "--model"}})};
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(FitRequest, ErrorsNameFieldsThatAProgramRenames) {
  FitRequest r;
  r.numerator_terms = 3;  // the analytic fitter by default
  EXPECT_EQ(refusal(r).first, "numerator_terms applies to the rational fitters, not to ");
  EXPECT_EQ(refusal(r).second, "--np applies to the rational fitters, not to ");
  r.fitter = "rational-ls";
  r.numerator_terms = 0;
  EXPECT_EQ(refusal(r).second, "--np must be at least 1");
  FitRequest a;
  EXPECT_EQ(refusal(a).first, "model EXPR is required (or init MODEL to refit a model)");
  EXPECT_EQ(refusal(a).second, "--model EXPR is required (or init MODEL to refit a model)");
}

TEST(FitRequest, FieldsOfTheOtherFamilyAreRefusedWhenSetNotIgnored) {
  FitRequest r;
  r.fitter = "RATIONAL-LS";
  r.numerator_terms = r.denominator_terms = 3;
  EXPECT_NO_THROW(r.validate());
  r.metric = "l2";  // the default value, but set
  EXPECT_EQ(refusal(r).first, "metric applies to the analytic fitters, not to RATIONAL-LS");
  r.metric.reset();
  r.allow_poles = false;
  EXPECT_NO_THROW(r.validate());
  r.fitter = "rational-qp";
  EXPECT_NO_THROW(r.validate());  // allow_poles set but false
  r.allow_poles = true;
  EXPECT_EQ(refusal(r).first,
            "allow_poles applies to rational-ls only: the interval fitters keep q >= "
            "denominator_floor at the samples");
}

TEST(FieldNames, UnmarkedTextIsUnchangedAndUnknownFieldsKeepTheirNames) {
  EXPECT_EQ(with_field_names("no field here"), "no field here");
  EXPECT_EQ(
      with_field_names("give " + field("dt") + " or " + field("dt_relative"), {{"dt", "--dt"}}),
      "give --dt or dt_relative");
  EXPECT_EQ(Error(ExitCode::kUsage, field("x") + " is bad").what(), std::string("x is bad"));
}

// A CARTESIAN dataset of a constant albedo, written as a stream.
void write_lambert(const std::string& path, double albedo) {
  stream::Header h;
  h.parametrization = param::Parametrization::kCartesian;
  h.dim_in = 6;
  h.dim_out = 1;
  h.history = {"made by hand"};
  stream::SampleBlock b(6, 1, false);
  for (int i = 0; i < 50; ++i) {
    const double t = 0.02 * i, s = std::sqrt(1 - t * t * 0.25);
    const double d[6] = {0.5 * t, 0, s, 0, 0.5 * t, s};
    const double y = albedo / M_PI;
    b.push_back(d, &y);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  {
    stream::StreamWriter w(fd);
    w.begin(h);
    w.append(b.view());
    w.finish();
    w.close();
  }
  ::close(fd);
}

TEST(FitDoor, AnalyticAndRationalFitsCarryTheirOrigin) {
  test::TempFile file("lambert.stream");
  write_lambert(file.path(), 0.4);
  FitRequest r;
  r.model = "lambert";
  r.command_line = "fit it";
  stream::StreamReader in(file.path());
  const model::Model m = fit(in, r);
  EXPECT_NEAR(m.parameter("kd").values[0], 0.4, 1e-9);
  EXPECT_EQ(m.fit_summary().fitter, "ceres");
  ASSERT_EQ(m.origin().history.size(), 2u);
  EXPECT_EQ(m.origin().history[1], "fit it");
  EXPECT_FALSE(report(m).empty());

  FitRequest q;
  q.fitter = "rational-ls";
  q.numerator_terms = q.denominator_terms = 1;
  stream::StreamReader again(file.path());
  const model::Model f = fit(again, q);
  ASSERT_NE(f.rational(), nullptr);
  EXPECT_EQ(f.fit_summary().fitter, "rational-ls");
  EXPECT_EQ(f.origin().history[0], "made by hand");
}

TEST(FitDoor, ABadRequestIsRefusedBeforeTheInputIsOpened) {
  FitRequest r;
  r.fitter = "rational-ls";
  r.numerator_terms = 0;
  bool opened = false;
  const DatasetSource input = [&]() -> stream::StreamReader& {
    opened = true;
    throw NoInputError("opened");
  };
  EXPECT_THROW(fit(input, r), UsageError);
  EXPECT_FALSE(opened);
}

}  // namespace
}  // namespace alta::fit
