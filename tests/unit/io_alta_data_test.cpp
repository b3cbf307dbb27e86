#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "alta/error.h"
#include "alta/io/alta_data_reader.h"
#include "alta/io/alta_data_writer.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

using stream::Confidence;
using stream::SampleCollector;
using test::TempFile;

SampleCollector::Dataset read_text(const std::string& content) {
  TempFile f("data.alta");
  f.write(content);
  SampleCollector c;
  read_alta_data(f.path(), c);
  EXPECT_EQ(c.datasets().size(), 1u);
  return std::move(c.datasets().front());
}

std::string write_text(const SampleCollector::Dataset& d, bool binary = false) {
  TempFile f("out");
  int fd = f.open_for_writing();
  if (binary) {
    AltaBinaryWriter w(fd, f.path());
    w.begin(d.header);
    w.append(d.samples.view());
    w.finish();
    w.write();
  } else {
    AltaTextWriter w(fd, f.path());
    w.begin(d.header);
    w.append(d.samples.view());
    w.finish();
  }
  ::close(fd);
  return f.read();
}

std::string error_of(const std::string& content) {
  try {
    read_text(content);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AltaText, ReadsHeaderKeysAndSamples) {
  auto d = read_text(
      "#ALTA_BEGIN_HEADER\n#DIM 3 3\n#PARAM_IN rusin_th_td_pd\n#PARAM_OUT RGB_COLOR\n#VS 0\n"
      "#SAMPLE \"gold\"\n# free comment\n#ALTA_END_HEADER\n"
      "0 0.5 1.5\t0.25 0.5 1e-3\n\n# between\n1 2 3 4 5 6\r\n");
  EXPECT_EQ(d.header.parametrization, param::Parametrization::kRusinThTdPd);
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kRgb);
  EXPECT_EQ(d.header.units, param::Units::kPerSteradian);
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.samples.values()[2], 1e-3);
  EXPECT_EQ(d.samples.inputs()[5], 3.0);
  ASSERT_EQ(d.header.metadata.size(), 2u);
  EXPECT_EQ(d.header.metadata[0].key, "SAMPLE");
  EXPECT_EQ(d.header.metadata[0].value, "\"gold\"");
  EXPECT_EQ(d.header.metadata[1].key, "#");
  EXPECT_EQ(d.header.metadata[1].value, "free comment");
}

// The input buffer starts far smaller than this and grows for a line
// longer than itself, wherever in the buffer that line starts.
TEST(AltaText, ReadsLinesLongerThanTheReadBuffer) {
  const std::string value(300000, 'v');
  const std::string padding(200000, ' ');
  auto d = read_text("#DIM 1 1\n#LONG " + value + "\n" + padding + "1 2\n3" + padding + "4\n");
  ASSERT_EQ(d.header.metadata.size(), 1u);
  EXPECT_EQ(d.header.metadata[0].value, value);
  EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{1, 3}));
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{2, 4}));
}

// Samples of many values arrive in blocks of at most 8 MiB, reserved as
// such, not in blocks of kChunkSamples reserved before the first row (a
// fuzzing finding: "#DIM 1 2625" and "#VS 1" reserved 4 GiB).
TEST(AltaText, WideSamplesArriveInBlocksOfAtMost8MiB) {
  struct Counter : stream::SampleSink {
    void begin(const stream::Header&) override {}
    void append(const stream::SampleView& v) override {
      largest = std::max(largest, v.count);
      total += v.count;
    }
    void finish() override {}
    std::size_t largest = 0, total = 0;
  } counter;
  std::string text = "#DIM 1 4096\n";
  for (int i = 0; i < 300; ++i) {
    text += std::to_string(i);
    for (int c = 0; c < 4096; ++c) text += " 0";
    text += "\n";
  }
  TempFile f("wide.alta");
  f.write(text);
  read_alta_data(f.path(), counter);
  EXPECT_EQ(counter.total, 300u);
  EXPECT_EQ(counter.largest, (std::size_t{8} << 20) / (4097 * sizeof(double)));
}

TEST(AltaText, ReadsIntervalsForEveryChannel) {
  auto d2 = read_text("#DIM 1 2\n#VS 2\n0.5 1 2 0.9 1.1 1.5 2.5\n");
  EXPECT_EQ(d2.header.confidence, Confidence::kAsymmetric);
  EXPECT_EQ(d2.samples.lower(), (alta::stream::SampleArray{0.9, 1.5}));
  EXPECT_EQ(d2.samples.upper(), (alta::stream::SampleArray{1.1, 2.5}));
  auto d1 = read_text("#DIM 1 2\n#VS 1\n0.5 1 2 0.25 0.5\n");
  EXPECT_EQ(d1.header.confidence, Confidence::kSymmetric);
  EXPECT_EQ(d1.samples.lower(), (alta::stream::SampleArray{0.75, 1.5}));
  EXPECT_EQ(d1.samples.upper(), (alta::stream::SampleArray{1.25, 2.5}));
}

TEST(AltaText, KeepsNoParamOutAndUnknownInput) {
  auto d = read_text("#DIM 1 1\n#VS 0\n#PARAM_IN  UNKNOWN \n9.65E0\t\t0.0082E0 \n");
  EXPECT_EQ(d.header.parametrization, param::Parametrization::kUnknownInput);
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kUnspecified);
  EXPECT_EQ(d.samples.inputs()[0], 9.65);
  EXPECT_EQ(write_text(d).find("#PARAM_OUT"), std::string::npos);
}

TEST(AltaText, ErrorsNameTheLineAndTheFix) {
  EXPECT_NE(error_of("1 2\n").find("no #DIM"), std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n1 2\n1\n").find("line 3 has 1 numbers"), std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n1 2 3\n").find("line 2 has more than 2 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n1 nan\n").find("line 2: 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n1 inf\n").find("not a finite"), std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n1 x2\n").find("'x2' is not a number"), std::string::npos);
  EXPECT_NE(error_of("#DIM 1 1\n#VS 2\n1 2 3 1\n").find("above its upper bound"),
            std::string::npos);
  EXPECT_NE(error_of("#DIM 3 1\n#PARAM_IN NOPE\n").find("unknown parametrization 'NOPE'"),
            std::string::npos);
  EXPECT_NE(error_of("#DIM 2 1\n#PARAM_IN RUSIN_TH_TD_PD\n").find("has 3 coordinates"),
            std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
}

TEST(AltaText, WritesNumbersThatReadBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  SampleCollector::Dataset d;
  d.header.dim_in = 2;
  d.header.dim_out = 1;
  d.header.confidence = Confidence::kAsymmetric;
  d.header.metadata = {{"KEY", "value with spaces"}, {"#", "comment"}};
  d.header.history = {"alta-read-text 'a b.alta'"};
  d.samples.reset(2, 1, true);
  const double specials[] = {0.0, -0.0, 5e-324, std::numeric_limits<double>::max(), 0.1, 1.0 / 3};
  for (double s : specials) {
    double in[2] = {s, -s}, v = s, lo = s - 1, up = s + 1;
    d.samples.push_back(in, &v, &lo, &up);
  }
  for (int i = 0; i < 1000; ++i) {
    double in[2] = {u(rng), std::ldexp(u(rng), -900)}, v = u(rng), lo = v - 1, up = v + 2;
    d.samples.push_back(in, &v, &lo, &up);
  }
  auto back = read_text(write_text(d));
  EXPECT_EQ(back.header, d.header);
  EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
  EXPECT_EQ(back.samples.values(), d.samples.values());
  EXPECT_EQ(back.samples.lower(), d.samples.lower());
  EXPECT_EQ(back.samples.upper(), d.samples.upper());
  // And the text form is a fixed point.
  EXPECT_EQ(write_text(back), write_text(d));
}

TEST(AltaText, KeepsKindsAndUnitsAltaHasNoNameFor) {
  for (auto kind : {param::OutputKind::kLuminance, param::OutputKind::kSpectral,
                    param::OutputKind::kRgb, param::OutputKind::kUnspecified})
    for (auto units : {param::Units::kUnspecified, param::Units::kPerSteradian,
                       param::Units::kPerSteradianCosine, param::Units::kEnergy}) {
      SampleCollector::Dataset d;
      d.header.dim_in = 1;
      d.header.output_kind = kind;
      d.header.units = units;
      d.header.dim_out = kind == param::OutputKind::kRgb ? 3 : 1;
      if (kind == param::OutputKind::kSpectral) d.header.wavelengths = {550};
      d.samples.reset(1, d.header.dim_out, false);
      auto back = read_text(write_text(d));
      EXPECT_EQ(back.header.output_kind, kind) << write_text(d);
      EXPECT_EQ(back.header.units, units) << write_text(d);
    }
}

TEST(AltaText, VersionBeforeFormatBinaryIsNotMetadata) {
  std::string text = "#DIM 1 1\n#VERSION 0\n#FORMAT binary\n#SAMPLE_COUNT 1\n#ALTA_END_HEADER\n";
  double row[2] = {1, 2};
  text.append(reinterpret_cast<const char*>(row), sizeof row);
  auto d = read_text(text);
  EXPECT_TRUE(d.header.metadata.empty());
  auto t = read_text("#DIM 1 1\n#VERSION 3\n1 2\n");
  ASSERT_EQ(t.header.metadata.size(), 1u);
  EXPECT_EQ(t.header.metadata[0].value, "3");
}

TEST(AltaBinary, MatchesTheTextFixtureOfTheSameSamples) {
  SampleCollector text, binary;
  read_alta_data(test::test_data("brdf_small_simu_two_layers_txt.alta"), text);
  read_alta_data(test::test_data("brdf_small_simu_two_layers_binary.alta"), binary);
  const auto& t = text.datasets().at(0);
  const auto& b = binary.datasets().at(0);
  ASSERT_EQ(b.samples.size(), 29u);
  ASSERT_EQ(t.samples.size(), 29u);
  EXPECT_EQ(b.header.sample_count, std::optional<std::uint64_t>(29));
  for (std::size_t i = 0; i < t.samples.inputs().size(); ++i)
    EXPECT_NEAR(b.samples.inputs()[i], t.samples.inputs()[i], 1e-16);
  for (std::size_t i = 0; i < t.samples.values().size(); ++i)
    EXPECT_NEAR(b.samples.values()[i], t.samples.values()[i], 1e-16);
}

TEST(AltaBinary, RoundTripsWithOrWithoutAKnownCount) {
  SampleCollector binary;
  read_alta_data(test::test_data("brdf_small_simu_two_layers_binary.alta"), binary);
  auto d = binary.datasets().at(0);
  for (bool known : {true, false}) {
    if (!known) d.header.sample_count.reset();
    auto back = read_text(write_text(d, /*binary=*/true));
    EXPECT_EQ(back.samples.inputs(), d.samples.inputs());
    EXPECT_EQ(back.samples.values(), d.samples.values());
    EXPECT_EQ(back.header.sample_count, std::optional<std::uint64_t>(29));
  }
}

// Metadata keys that the reader would take for its own (a text file's
// #VERSION, kept as metadata, beside binary data's own #VERSION 0; an
// escaped key that reads as DIM) or cut at a space are written escaped, and
// read back as the metadata they are, in text and in binary (fuzzing
// findings: ALTA binary written from a text file with #VERSION did not read
// back).
TEST(AltaText, WritesMetadataKeysThatReadBackAsMetadata) {
  auto d = read_text(
      "#DIM 1 1\n#HEADER_ESCAPES backslash\n#\\x44IM 2 2\n#A\\x20B c\n#HISTORY\\x20 h\n"
      "#VERSION 7\n1 2\n");
  const std::vector<stream::MetadataEntry> expected = {
      {"DIM", "2 2"}, {"A B", "c"}, {"HISTORY ", "h"}, {"VERSION", "7"}};
  ASSERT_EQ(d.header.metadata, expected);
  for (bool binary : {false, true}) {
    const std::string written = write_text(d, binary);
    auto back = read_text(written);
    EXPECT_EQ(back.header.metadata, expected) << written;
    EXPECT_EQ(back.samples.values(), d.samples.values());
  }
}

// Metadata whose lines would mark an ALTA function file (an ASTM file's
// header line "FUNC x" or "ALTA_FUNC x" kept as metadata) reads back as
// data with that metadata, not as a model.
TEST(AltaText, WritesMetadataKeysThatMarkFunctionFilesEscaped) {
  SampleCollector::Dataset d;
  d.header.dim_in = 1;
  d.header.dim_out = 1;
  d.header.metadata = {{"FUNC", "x"}, {"ALTA_FUNC", "y"}, {"ALTA", "FUNC z"}, {"ALTAFUNC", "w"}};
  const double in = 0.5, value = 2;
  d.samples = stream::SampleBlock(1, 1, false);
  d.samples.push_back(&in, &value);
  for (bool binary : {false, true}) {
    const std::string written = write_text(d, binary);
    EXPECT_EQ(written.find("\n#FUNC"), std::string::npos) << written;
    EXPECT_NE(written.find("\n#ALTAFUNC w"), std::string::npos) << written;
    auto back = read_text(written);
    EXPECT_EQ(back.header.metadata, d.header.metadata) << written;
    EXPECT_EQ(back.samples.values(), d.samples.values());
  }
}

TEST(AltaBinary, RefusesBoundsAndReportsTruncation) {
  SampleCollector::Dataset d;
  d.header.dim_in = 1;
  d.header.dim_out = 1;
  d.header.confidence = Confidence::kSymmetric;
  EXPECT_THROW(write_text(d, true), DataError);
  std::string text = "#DIM 1 1\n#FORMAT binary\n#SAMPLE_COUNT 3\n#ALTA_END_HEADER\n";
  double rows[4] = {1, 2, 3, 4};
  text.append(reinterpret_cast<const char*>(rows), sizeof rows);
  EXPECT_NE(error_of(text).find("truncated ALTA binary data"), std::string::npos);
}

}  // namespace
}  // namespace alta::io
