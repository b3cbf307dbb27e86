#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/astm.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

using stream::SampleCollector;
using test::TempFile;

SampleCollector::Dataset read(const std::string& content, const AstmReadOptions& options = {},
                              AstmReadSummary* summary = nullptr) {
  TempFile f("file.astm");
  f.write(content);
  SampleCollector c;
  const auto s = read_astm(f.path(), c, options);
  if (summary) *summary = s;
  EXPECT_EQ(c.datasets().size(), 1u);
  return std::move(c.datasets().at(0));
}

// The message of the DataError reading content throws, with "file.astm"
// for the file's path; "no error" if it reads.
std::string error_of(const std::string& content, const AstmReadOptions& options = {}) {
  TempFile f("file.astm");
  f.write(content);
  SampleCollector c;
  try {
    read_astm(f.path(), c, options);
  } catch (const DataError& e) {
    std::string m = e.what();
    for (std::size_t at; (at = m.find(f.path())) != std::string::npos;)
      m.replace(at, f.path().size(), "file.astm");
    return m;
  }
  return "no error";
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

const std::string kHead =
    "LAB_NAME Cornell University, Program of Computer Graphics\n"
    "LAB_OPERATOR Eric P. F. Lafortune\n\n"
    "SAMPLE_NAME Blue Lucite\n"
    "MEAS_DATE UNKNOWN\n";

TEST(Astm, ReadsCornellsSpectralLayout) {
  AstmReadSummary s;
  const auto d = read(kHead +
                          "NUM_POINTS 2\n"
                          "VARS theta_i,phi_i,theta_s,phi_s,400nm,412.5nm,700nm\n\n"
                          "0.872665,0.000000,0.573513,0.000000,0.014369,0.018226,0.000008\n"
                          "0.698132,0.000000,0.427512,-0.261799,0.011407,1e-3,24.972427\n",
                      {}, &s);
  const auto& h = d.header;
  EXPECT_EQ(h.parametrization, param::Parametrization::kSphericalTlPlTvPv);
  EXPECT_EQ(h.dim_in, 4);
  EXPECT_EQ(h.output_kind, param::OutputKind::kSpectral);
  EXPECT_EQ(h.units, param::Units::kPerSteradian);
  EXPECT_EQ(h.dim_out, 3);
  EXPECT_EQ(h.wavelengths, (std::vector<double>{400, 412.5, 700}));
  EXPECT_FALSE(h.sample_count.has_value());
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{0.872665, 0.0, 0.573513, 0.0, 0.698132,
                                                           0.0, 0.427512, -0.261799}));
  EXPECT_EQ(d.samples.values(),
            (alta::stream::SampleArray{0.014369, 0.018226, 0.000008, 0.011407, 1e-3, 24.972427}));
  // SAMPLE and ORIGIN first, then every header line before VARS as written
  // but NUM_POINTS, which is checked (a count kept would go stale in a clip).
  ASSERT_EQ(h.metadata.size(), 6u);
  EXPECT_EQ(h.metadata[0].key, "SAMPLE");
  EXPECT_EQ(h.metadata[0].value, "\"Blue Lucite\"");
  EXPECT_EQ(h.metadata[1].key, "ORIGIN");
  EXPECT_CONTAINS(h.metadata[1].value, "\"ASTM E1392 file ");
  EXPECT_EQ(h.metadata[2].key, "LAB_NAME");
  EXPECT_EQ(h.metadata[2].value, "Cornell University, Program of Computer Graphics");
  EXPECT_EQ(h.metadata[3].key, "LAB_OPERATOR");
  EXPECT_EQ(h.metadata[4].key, "SAMPLE_NAME");
  EXPECT_EQ(h.metadata[4].value, "Blue Lucite");
  EXPECT_EQ(h.metadata[5].key, "MEAS_DATE");
  EXPECT_EQ(s.rows, 2u);
  EXPECT_EQ(s.num_points, 2u);
  EXPECT_EQ(s.values, 3);
  EXPECT_FALSE(s.three_angles);
  EXPECT_EQ(s.columns.size(), 7u);
  EXPECT_EQ(s.columns[5], "412.5nm");
}

// Columns by name, in any order and case; fields separated by commas,
// blanks or both; CRLF lines; trailing separators.
TEST(Astm, ReadsRgbColumnsByNameInAnyOrder) {
  const auto d = read(
      "VARS B, g, R, PHI_S, Theta_S, phi_i, theta_i\r\n"
      "3, 2, 1, -2.5, 0.5, 0.25, 0.125,\r\n"
      "6 5 4 -3 0.75 -1 1e-1 , ,\r\n"
      "\t9,8\t7, +1 ,0,0,0\r\n");
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kRgb);
  EXPECT_EQ(d.header.dim_out, 3);
  EXPECT_TRUE(d.header.wavelengths.empty());
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(d.samples.inputs(),
            (alta::stream::SampleArray{0.125, 0.25, 0.5, -2.5, 0.1, -1, 0.75, -3, 0, 0, 0, 1}));
  // No SAMPLE_NAME: the file's name without its extension.
  EXPECT_EQ(d.header.metadata.at(0).value, "\"file\"");
}

TEST(Astm, ReadsXyz) {
  const auto d = read("VARS theta_i phi_i theta_s phi_s X Y Z\n0 0 0.5 3.14 0.25 0.5 0.75\n");
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kXyz);
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{0.25, 0.5, 0.75}));
  EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{0, 0, 0.5, 3.14}));
}

TEST(Astm, ReadsOneBrdfColumnAsLuminance) {
  const auto d = read("NUM_POINTS 1\nVARS theta_i,phi_i,theta_s,phi_s,BRDF\n0.1,0.2,0.3,0.4,0.5\n");
  EXPECT_EQ(d.header.output_kind, param::OutputKind::kLuminance);
  EXPECT_EQ(d.header.units, param::Units::kPerSteradian);
  EXPECT_EQ(d.samples.values(), (alta::stream::SampleArray{0.5}));
}

// Without phi_i, the light is in the plane phi = 0 and phi_s the view's
// azimuth from it.
TEST(Astm, ReadsThreeAnglesWithTheLightAtAzimuthZero) {
  AstmReadSummary s;
  const auto d =
      read("VARS theta_i,theta_s,phi_s,R,G,B\n0.5,0.25,-3,1,2,3\n0.5,0.5,3,4,5,6\n", {}, &s);
  EXPECT_TRUE(s.three_angles);
  EXPECT_EQ(d.header.parametrization, param::Parametrization::kSphericalTlPlTvPv);
  EXPECT_EQ(d.samples.inputs(), (alta::stream::SampleArray{0.5, 0, 0.25, -3, 0.5, 0, 0.5, 3}));
}

TEST(Astm, ReadsSpectralNamesWithBlanksAndAnyCase) {
  const auto d = read("VARS theta_i,phi_i,theta_s,phi_s,400 nm,450NM, 500.25nm \n0,0,0,0,1,2,3\n");
  EXPECT_EQ(d.header.wavelengths, (std::vector<double>{400, 450, 500.25}));
}

TEST(Astm, ConvertsDegreesWhenTold) {
  AstmReadOptions degrees;
  degrees.angle_unit = AngleUnit::kDegrees;
  AstmReadSummary s;
  const auto d = read("VARS theta_i,phi_i,theta_s,phi_s,BRDF\n45,-90,30,180,1\n", degrees, &s);
  const double deg = std::numbers::pi / 180;
  EXPECT_EQ(d.samples.inputs(),
            (alta::stream::SampleArray{45 * deg, -90 * deg, 30 * deg, 180 * deg}));
  EXPECT_EQ(s.angle_unit, AngleUnit::kDegrees);
}

TEST(Astm, RefusesAnglesBeyondTwoPiUnlessToldTheUnit) {
  const std::string file =
      "VARS theta_i,phi_i,theta_s,phi_s,BRDF\n0.5,0,0.5,3.14,1\n45,0,30,180,1\n";
  const std::string e = error_of(file);
  EXPECT_CONTAINS(e, "file.astm line 3: field 1 (theta_i) is 45, beyond 2 pi");
  EXPECT_CONTAINS(e, "look like degrees (angle_unit)");
  AstmReadOptions radians;
  radians.angle_unit = AngleUnit::kRadians;
  EXPECT_EQ(read(file, radians).samples.inputs()[4], 45.0);
  // 2 pi written to six decimals is within the limit, and negative
  // azimuths are directions like any other.
  EXPECT_EQ(error_of("VARS theta_i,phi_i,theta_s,phi_s,BRDF\n0,-6.283185,0,6.283186,1\n"),
            "no error");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,BRDF\n0,0,0,-7,1\n"),
                  "field 4 (phi_s) is -7, beyond 2 pi");
}

// --- errors: each names the file, the line and what is wrong -------------------

const std::string kVars = "VARS theta_i,phi_i,theta_s,phi_s,R,G,B\n";

TEST(Astm, RowsWithTheWrongNumberOfFields) {
  EXPECT_EQ(error_of(kVars + "0,0,0,0,1,2,3\n0,0,0,0,1,2\n"),
            "file.astm line 3 has 6 fields; VARS names 7 columns "
            "(theta_i,phi_i,theta_s,phi_s,R,G,B)");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,3,4\n"), "file.astm line 2 has more than 7 fields");
  // A file cut in a row.
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,3\n0,0,0.5"), "file.astm line 3 has 3 fields");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,,3\n"),
                  "file.astm line 2: field 6 (G) is empty; fields are separated by one comma");
  EXPECT_CONTAINS(error_of(kVars + ",0,0,0,0,1,2,3\n"), "field 1 (theta_i) is empty");
  // An empty field beyond the columns, then another field (a fuzzing
  // finding: the message named the column after the last).
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,3,,4\n"),
                  "file.astm line 2 has more than 7 fields");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,3,\r,4\n"), "line 2 has more than 7 fields");
}

TEST(Astm, FieldsThatAreNotFiniteNumbers) {
  EXPECT_EQ(error_of(kVars + "0,0,0,0,1,2,3\n0,0,0x1,0,1,2,3\n"),
            "file.astm line 3: field 3 (theta_s) '0x1' is not a number");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,abc\n"), "field 7 (B) 'abc' is not a number");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,nan,2,3\n"),
                  "field 5 (R) 'nan' is not a finite number");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,inf,3\n"),
                  "field 6 (G) 'inf' is not a finite number");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,1e999\n"), "field 7 (B) '1e999' is out of range");
  EXPECT_CONTAINS(error_of(kVars + "0,0,0,0,1,2,3;\n"), "'3;' is not a number");
  EXPECT_CONTAINS(error_of(kVars + "# a comment\n"), "field 1 (theta_i) '#' is not a number");
}

TEST(Astm, NumPointsMustMatchTheRows) {
  EXPECT_EQ(error_of("NUM_POINTS 3\n" + kVars + "0,0,0,0,1,2,3\n0,0,0,0,1,2,3\n"),
            "truncated ASTM file? file.astm holds 2 rows, but NUM_POINTS (line 1) says 3");
  EXPECT_EQ(error_of("NUM_POINTS 1\n" + kVars + "0,0,0,0,1,2,3\n\n0,0,0,0,1,2,3\n"),
            "file.astm line 5 is row 2, but NUM_POINTS (line 1) says 1 row");
  EXPECT_CONTAINS(error_of("NUM_POINTS many\n" + kVars),
                  "line 1: NUM_POINTS needs a count of rows, not 'many'");
  EXPECT_CONTAINS(error_of("NUM_POINTS -1\n" + kVars), "not '-1'");
  EXPECT_CONTAINS(error_of("NUM_POINTS\n" + kVars), "not ''");
  EXPECT_CONTAINS(error_of("NUM_POINTS 99999999999999999999\n" + kVars), "is out of range");
  EXPECT_CONTAINS(error_of("NUM_POINTS 1\nNUM_POINTS 1\n" + kVars),
                  "line 2: a second NUM_POINTS line (the first is line 1)");
  // Without NUM_POINTS, any number of rows; none is an empty dataset.
  EXPECT_EQ(read(kVars).samples.size(), 0u);
  EXPECT_EQ(read("NUM_POINTS 0\n" + kVars + "\n\n").samples.size(), 0u);
}

// A header claiming 10^12 rows costs nothing: the reader allocates by the
// rows that arrive, in blocks.
TEST(Astm, HugeNumPointsCostsNothing) {
  struct Counter : stream::SampleSink {
    void begin(const stream::Header& h) override { count = h.sample_count; }
    void append(const stream::SampleView& v) override { total += v.count; }
    void finish() override { finished = true; }
    std::optional<std::uint64_t> count;
    std::size_t total = 0;
    bool finished = false;
  } counter;
  TempFile f("huge.astm");
  f.write("NUM_POINTS 1000000000000\n" + kVars + "0,0,0,0,1,2,3\n");
  try {
    read_astm(f.path(), counter);
    FAIL() << "read";
  } catch (const DataError& e) {
    EXPECT_CONTAINS(std::string(e.what()),
                    "holds 1 row, but NUM_POINTS (line 1) says 1000000000000");
  }
  EXPECT_FALSE(counter.count.has_value());
  EXPECT_FALSE(counter.finished);
}

TEST(Astm, ManyRowsArriveInBlocks) {
  struct Counter : stream::SampleSink {
    void begin(const stream::Header&) override {}
    void append(const stream::SampleView& v) override {
      largest = std::max(largest, v.count);
      total += v.count;
      last = v.values[v.count - 1];
    }
    void finish() override {}
    std::size_t largest = 0, total = 0;
    double last = 0;
  } counter;
  std::string text = "NUM_POINTS 70000\nVARS theta_i,phi_i,theta_s,phi_s,BRDF\n";
  for (int i = 0; i < 70000; ++i) text += "0,0,0,0," + std::to_string(i) + "\n";
  TempFile f("many.astm");
  f.write(text);
  const auto s = read_astm(f.path(), counter);
  EXPECT_EQ(s.rows, 70000u);
  EXPECT_EQ(counter.total, 70000u);
  EXPECT_EQ(counter.largest, stream::kChunkSamples);
  EXPECT_EQ(counter.last, 69999.0);
}

TEST(Astm, UnknownColumnsAreNamed) {
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,BRDF,pol_i,phi_d\n"),
                  "file.astm line 1: VARS names columns 'pol_i', 'phi_d' that alta does not know");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,400\n"), "a column '400' that alta");
}

TEST(Astm, ColumnsThatDoNotMakeADataset) {
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,phi_s,R,G,B\n"), "VARS names no theta_s column");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,R,G,B\n"), "VARS names no phi_s column");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s\n"), "VARS names no value columns");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,R,B\n"),
                  "VARS names some of R, G, B but not G");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,Y\n"), "not X and Z");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,R,G,B,400nm\n"),
                  "VARS mixes R, G, B columns with wavelength ones (column 8 '400nm')");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,X,Y,Z,R\n"), "mixes X, Y, Z columns");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,BRDF,BRDF\n"), "names BRDF twice");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,R,G,B,r\n"),
                  "names R twice (columns 5 and 8)");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,THETA_I,theta_s,phi_s,BRDF\n"),
                  "names theta_i twice (columns 1 and 3)");
  EXPECT_CONTAINS(error_of("VARS theta_i,,theta_s,phi_s,BRDF\n"), "column 2 has no name");
  EXPECT_CONTAINS(error_of("VARS\n"), "VARS names no columns");
}

TEST(Astm, WavelengthsMustIncrease) {
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,400nm,500nm,450nm\n"),
                  "VARS column 7 '450nm' does not follow 500 nm: the wavelengths of a file must "
                  "increase");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,400nm,400.0nm\n"),
                  "column 6 '400.0nm' does not follow 400 nm");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,0nm\n"),
                  "column 5 '0nm': a wavelength is a positive, finite number of nanometres");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,-400nm\n"), "positive, finite");
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,nannm\n"), "positive, finite");
  std::string wide = "VARS theta_i,phi_i,theta_s,phi_s";
  for (int k = 1; k <= 4097; ++k) wide += "," + std::to_string(k) + "nm";
  EXPECT_CONTAINS(error_of(wide + "\n"), "names more than 4096 wavelengths");
}

TEST(Astm, FilesWithoutVarsOrRows) {
  EXPECT_EQ(error_of(""), "file.astm is empty; did an upstream command fail?");
  EXPECT_CONTAINS(error_of(kHead + "NUM_POINTS 2\n\n"), "file.astm has no VARS line");
  EXPECT_CONTAINS(error_of("\n\n \n"), "has no VARS line");
  EXPECT_CONTAINS(error_of("SAMPLE_NAME x\n0.1,0,0,0,1,2,3\n"),
                  "file.astm line 2 looks like a row of numbers, but no VARS line before it");
}

TEST(Astm, FilesOfOtherFormatsAreNamed) {
  EXPECT_CONTAINS(error_of("#DIM 3 1\n0 0 0 1\n"),
                  "file.astm is not an ASTM E1392 file: it looks like ALTA text data, try "
                  "alta-read-text");
  std::string merl(12, '\0');
  merl[0] = 90;
  merl[4] = 90;
  merl[8] = static_cast<char>(180);
  EXPECT_CONTAINS(error_of(merl + std::string(100, '\0')), "try alta-read-merl");
  EXPECT_CONTAINS(error_of(std::string("\x01\x02\x03\0 VARS", 9)),
                  "is not an ASTM E1392 file: it is not text");
}

// Hostile inputs: what a file claims or holds costs no more than the
// bounds of the header.
TEST(Astm, LongLinesAndLongHeadersAreRefused) {
  EXPECT_CONTAINS(error_of("VARS theta_i,phi_i,theta_s,phi_s,BRDF\n" +
                           std::string(kMaxAstmLineBytes + 10, '1') + "\n"),
                  "file.astm line 2 is longer than 16777216 bytes");
  std::string header;
  while (header.size() <= kMaxAstmHeaderBytes) header += "KEY " + std::string(1000, 'v') + "\n";
  EXPECT_CONTAINS(error_of(header + kVars),
                  "has more than 1048576 bytes of header lines and no VARS line");
}

TEST(Astm, KeepsOddHeaderLines) {
  const auto d =
      read("  LAB_NAME   a  b  \nMEAS_TIME\nSAMPLE_NAME\nvars theta_i,phi_i,theta_s,phi_s,brdf\n");
  ASSERT_EQ(d.header.metadata.size(), 5u);
  EXPECT_EQ(d.header.metadata[0].value, "\"file\"");  // an empty SAMPLE_NAME names nothing
  EXPECT_EQ(d.header.metadata[2].key, "LAB_NAME");
  EXPECT_EQ(d.header.metadata[2].value, "a  b");
  EXPECT_EQ(d.header.metadata[3].key, "MEAS_TIME");
  EXPECT_EQ(d.header.metadata[3].value, "");
}

// --- Cornell's files (../shared/data/astm) -----------------------------------

std::string shared_astm(const std::string& name) {
  return std::string(ALTA_SHARED_DATA) + "/astm/" + name;
}

// The rows of a file as numbers, read apart from the reader: what follows
// the VARS line, split at commas, each field by strtod.
std::vector<std::vector<double>> rows_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("VARS ", 0) != 0) {
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> r;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) r.push_back(std::strtod(f.c_str(), nullptr));
    rows.push_back(r);
  }
  return rows;
}

TEST(Astm, CornellsFilesReadExactly) {
  for (const char* name : {"acryl_blue.astm", "cayman.astm"}) {
    if (!std::filesystem::exists(shared_astm(name))) GTEST_SKIP() << "no shared data";
    SampleCollector c;
    const auto s = read_astm(shared_astm(name), c);
    EXPECT_EQ(s.rows, 1439u);
    EXPECT_EQ(s.num_points, 1439u);
    const auto& d = c.datasets().at(0);
    ASSERT_EQ(d.header.dim_out, 31);
    for (int k = 0; k < 31; ++k) EXPECT_EQ(d.header.wavelengths[k], 400.0 + 10 * k);
    const auto rows = rows_of(shared_astm(name));
    ASSERT_EQ(rows.size(), 1439u);
    ASSERT_EQ(d.samples.size(), 1439u);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), 35u);
      for (int k = 0; k < 4; ++k) ASSERT_EQ(d.samples.inputs()[4 * i + k], rows[i][k]) << i;
      for (int k = 0; k < 31; ++k) ASSERT_EQ(d.samples.values()[31 * i + k], rows[i][4 + k]) << i;
    }
  }
}

}  // namespace
}  // namespace alta::io
