// Tests of stats::Summarizer and format_summary, what alta-info prints:
// counts, ranges, sums and the count of samples with a negative value, on
// small datasets whose answers are worked out by hand, and the text laid out
// as its format says (labels left-aligned in 10 columns, numbers
// right-aligned in 24, in their shortest exact form).

#include <gtest/gtest.h>
#include <unistd.h>

#include <limits>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/stats/dataset_summary.h"
#include "alta/stream/reader.h"
#include "alta/stream/writer.h"
#include "test_util.h"

namespace alta::stats {
namespace {

using param::Parametrization;
using stream::Header;
using stream::SampleBlock;

constexpr double kInf = std::numeric_limits<double>::infinity();

Header header(Parametrization p, int dim_in, int dim_out) {
  Header h;
  h.parametrization = p;
  h.dim_in = dim_in;
  h.dim_out = dim_out;
  return h;
}

SampleBlock block(const Header& h,
                  const std::vector<std::pair<std::vector<double>, std::vector<double>>>& samples) {
  SampleBlock b(h.dim_in, h.dim_out, false);
  for (const auto& [x, y] : samples) b.push_back(x.data(), y.data());
  return b;
}

// Four samples of 2 -> 2, given in two appends (one, then three):
//   x            y
//   (0.5, -1)    (1, -2)      negative
//   (2, 3)       (-0.5, -1)   negative (one sample, two channels)
//   (-4, 0)      (3, 0)
//   (1, 10)      (-0, 4)      -0 is not below zero
// inputs: x0 in [-4, 2], x1 in [-1, 10]; values: y0 in [-0.5, 3], sum 3.5;
// y1 in [-2, 4], sum 1; 2 samples with a negative value.
const Header kHeader = header(Parametrization::kUnknownInput, 2, 2);

void summarize_four(Summarizer& s) {
  s.begin(kHeader);
  s.append(block(kHeader, {{{0.5, -1}, {1, -2}}}).view());
  s.append(block(kHeader, {{{2, 3}, {-0.5, -1}}, {{-4, 0}, {3, 0}}, {{1, 10}, {-0.0, 4}}}).view());
  s.finish();
}

TEST(StatsSummary, CountsAndRangesAcrossAppends) {
  Summarizer s;
  summarize_four(s);
  ASSERT_EQ(s.summaries().size(), 1u);
  const DatasetSummary& d = s.summaries()[0];
  EXPECT_EQ(d.header, kHeader);
  EXPECT_EQ(d.count, 4u);
  EXPECT_EQ(d.input_min, std::vector<double>({-4, -1}));
  EXPECT_EQ(d.input_max, std::vector<double>({2, 10}));
  EXPECT_EQ(d.value_min, std::vector<double>({-0.5, -2}));
  EXPECT_EQ(d.value_max, std::vector<double>({3, 4}));
  EXPECT_EQ(d.value_sum, std::vector<double>({3.5, 1}));
  EXPECT_EQ(d.negative_values, 2u);
}

// Each dataset has its own summary; nothing carries over from the first.
TEST(StatsSummary, OneSummaryPerDataset) {
  Summarizer s;
  summarize_four(s);
  const Header h = header(Parametrization::kUnknownInput, 1, 1);
  s.begin(h);
  s.append(block(h, {{{7}, {0.25}}, {{6}, {0.5}}}).view());
  s.finish();
  ASSERT_EQ(s.summaries().size(), 2u);
  EXPECT_EQ(s.summaries()[0].count, 4u);
  const DatasetSummary& d = s.summaries()[1];
  EXPECT_EQ(d.count, 2u);
  EXPECT_EQ(d.input_min, std::vector<double>({6}));
  EXPECT_EQ(d.input_max, std::vector<double>({7}));
  EXPECT_EQ(d.value_min, std::vector<double>({0.25}));
  EXPECT_EQ(d.value_max, std::vector<double>({0.5}));
  EXPECT_EQ(d.value_sum, std::vector<double>({0.75}));
  EXPECT_EQ(d.negative_values, 0u);
}

// A dataset without samples: count 0, empty ranges (min +inf, max -inf),
// and no range table in the text.
TEST(StatsSummary, EmptyDataset) {
  Summarizer s;
  s.begin(kHeader);
  s.append(SampleBlock(2, 2, false).view());
  s.finish();
  const DatasetSummary& d = s.summaries().at(0);
  EXPECT_EQ(d.count, 0u);
  EXPECT_EQ(d.input_min, std::vector<double>({kInf, kInf}));
  EXPECT_EQ(d.input_max, std::vector<double>({-kInf, -kInf}));
  EXPECT_EQ(d.value_sum, std::vector<double>({0, 0}));
  EXPECT_EQ(format_summary(d),
            "parametrization: UNKNOWN_INPUT\n"
            "dimensions:      2 -> 2\n"
            "values:          unspecified, unspecified\n"
            "confidence:      none\n"
            "samples:         0\n");
}

TEST(StatsSummary, AppendBeforeBeginIsAnInternalError) {
  Summarizer s;
  try {
    s.append(block(kHeader, {{{0, 0}, {1, 1}}}).view());
    ADD_FAILURE() << "append before begin did not throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::kInternal);
  }
}

// The same figures through a stream, as alta-info reads them: a file
// written in chunks, read back into the Summarizer.
TEST(StatsSummary, SummarizesAStream) {
  const Header h = header(Parametrization::kUnknownInput, 1, 1);
  test::TempFile f;
  const std::size_t n = stream::kChunkSamples + 10;
  {
    const int fd = f.open_for_writing();
    ASSERT_GE(fd, 0);
    stream::StreamWriter w(fd);
    w.begin(h);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(i), y = i % 2 ? -x : x;
      w.append_sample(&x, &y);
    }
    w.finish();
    w.close();
    ::close(fd);
  }
  stream::StreamReader r(f.path());
  Summarizer s;
  stream::copy_datasets(r, s);
  ASSERT_EQ(s.summaries().size(), 1u);
  const DatasetSummary& d = s.summaries()[0];
  EXPECT_EQ(d.count, n);
  EXPECT_EQ(d.input_min[0], 0.0);
  EXPECT_EQ(d.input_max[0], static_cast<double>(n - 1));
  // y = i for even i, -i for odd: n = 65,546 is even, so the largest even i
  // is n - 2 and the largest odd one n - 1.
  EXPECT_EQ(d.value_max[0], static_cast<double>(n - 2));
  EXPECT_EQ(d.value_min[0], -static_cast<double>(n - 1));
  // Pairs (2k, 2k + 1) sum to -1: n / 2 of them.
  EXPECT_EQ(d.value_sum[0], -static_cast<double>(n / 2));
  EXPECT_EQ(d.negative_values, n / 2);
}

// "  LABEL      " then each column right-aligned in 24, as format_summary
// lays out its table.
std::string row(const std::string& label, const std::vector<std::string>& columns) {
  std::string s = "  " + label + std::string(10 - label.size(), ' ');
  for (const auto& c : columns) s += " " + std::string(24 - c.size(), ' ') + c;
  return s + "\n";
}

TEST(StatsSummary, FormatsAsText) {
  Summarizer s;
  summarize_four(s);
  EXPECT_EQ(format_summary(s.summaries()[0]),
            "parametrization: UNKNOWN_INPUT\n"
            "dimensions:      2 -> 2\n"
            "values:          unspecified, unspecified\n"
            "confidence:      none\n"
            "samples:         4\n"
            "negative:        2 samples\n" +
                row("input", {"min", "max"}) + row("x0", {"-4", "2"}) + row("x1", {"-1", "10"}) +
                row("value", {"min", "max", "mean"}) + row("y0", {"-0.5", "3", "0.875"}) +
                row("y1", {"-2", "4", "0.25"}));
}

TEST(StatsSummary, FormatsHeaderDetails) {
  Header h = header(Parametrization::kRusinThTdPd, 3, 2);
  h.output_kind = param::OutputKind::kSpectral;
  h.units = param::Units::kPerSteradianCosine;
  h.wavelengths = {450, 632.5};
  h.confidence = stream::Confidence::kSymmetric;
  h.metadata = {{"SAMPLE", "\"gold\""}, {"#", "a comment"}};
  h.history = {"alta-read-text a.alta", "alta-clip --min 0,0,0"};
  Summarizer s;
  s.begin(h);
  s.finish();
  EXPECT_EQ(format_summary(s.summaries()[0]),
            "parametrization: RUSIN_TH_TD_PD\n"
            "dimensions:      3 -> 2\n"
            "values:          spectral, per-steradian-cosine\n"
            "wavelengths:     450 632.5\n"
            "confidence:      symmetric intervals\n"
            "samples:         0\n"
            "metadata:        SAMPLE \"gold\"\n"
            "metadata:        # a comment\n"
            "history 1:       alta-read-text a.alta\n"
            "history 2:       alta-clip --min 0,0,0\n");
  h.confidence = stream::Confidence::kAsymmetric;
  Summarizer t;
  t.begin(h);
  EXPECT_NE(format_summary(t.summaries()[0]).find("\nconfidence:      lower and upper bounds\n"),
            std::string::npos);
}

}  // namespace
}  // namespace alta::stats
