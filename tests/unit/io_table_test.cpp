#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/table.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

using stream::SampleCollector;
using test::TempFile;

constexpr double kDeg = std::numbers::pi / 180;

TableReadOptions spherical(const std::string& columns, AngleUnit unit = AngleUnit::kDegrees) {
  TableReadOptions o;
  parse_table_columns(columns, o);
  o.angle_unit = unit;
  return o;
}

std::vector<SampleCollector::Dataset> read(const std::string& content, const TableReadOptions& o,
                                           TableReadSummary* summary = nullptr) {
  TempFile f("lab.csv");
  f.write(content);
  SampleCollector c;
  const auto s = read_table(f.path(), c, o);
  if (summary) *summary = s;
  return std::move(c.datasets());
}

// The message read_table throws (DataError or UsageError), "lab.csv" for
// the path; "no error" if it reads.
std::string error_of(const std::string& content, const TableReadOptions& o) {
  TempFile f("lab.csv");
  f.write(content);
  SampleCollector c;
  try {
    read_table(f.path(), c, o);
  } catch (const Error& e) {
    std::string m = e.what();
    for (std::size_t at; (at = m.find(f.path())) != std::string::npos;)
      m.replace(at, f.path().size(), "lab.csv");
    return m;
  }
  return "no error";
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(Table, ReadsNamedColumnsOfACsvWithAHeaderRow) {
  TableReadSummary s;
  const auto d = read(
      "# run 12\n"
      "id,theta_out,theta_in,phi_in,phi_out,brdf,note\n"
      "a,30,10,0,180,0.5,ok\n"
      "b,45.5,20,90,0,1.25e-1,\"with, comma\"\n",
      spherical("theta_i=theta_in,phi_i=PHI_IN,theta_o=2,phi_o=phi_out,value=brdf"), &s);
  ASSERT_EQ(d.size(), 1u);
  const auto& h = d[0].header;
  EXPECT_EQ(h.parametrization, param::Parametrization::kSphericalTlPlTvPv);
  EXPECT_EQ(h.dim_in, 4);
  EXPECT_EQ(h.dim_out, 1);
  EXPECT_EQ(h.output_kind, param::OutputKind::kUnspecified);
  const alta::stream::SampleArray in = {10 * kDeg, 0,         30 * kDeg,   180 * kDeg,
                                        20 * kDeg, 90 * kDeg, 45.5 * kDeg, 0};
  EXPECT_EQ(d[0].samples.inputs(), in);
  EXPECT_EQ(d[0].samples.values(), (alta::stream::SampleArray{0.5, 0.125}));
  EXPECT_TRUE(s.header_row);
  EXPECT_EQ(s.delimiter, ',');
  EXPECT_EQ(s.rows, 2u);
  EXPECT_EQ(s.comment_lines, 1u);
  EXPECT_EQ(s.largest_angle, 180);
  const std::vector<stream::MetadataEntry> metadata = {
      {"SAMPLE", "\"lab\""},
      {"ORIGIN", "\"table " + std::string("lab.csv") + "\""},
      {"COLUMNS",
       "theta_l=3 (theta_in), phi_l=4 (phi_in), theta_v=2 (theta_out), phi_v=5 (phi_out), "
       "value=6 (brdf); degrees"},
      {"COMMENT", "run 12"}};
  ASSERT_EQ(h.metadata.size(), metadata.size());
  for (std::size_t k = 0; k < metadata.size(); ++k) {
    EXPECT_EQ(h.metadata[k].key, metadata[k].key);
    if (k != 1) {
      EXPECT_EQ(h.metadata[k].value, metadata[k].value);
    }
  }
}

TEST(Table, NamesColumnsFromTheLastCommentLineAndSplitsOnBlanks) {
  TableReadSummary s;
  const auto d = read("# lab file\n#  ti to   f\n  0.1  0.2   3\n0.3 0.4\t5\n",
                      spherical("theta_i=ti,theta_o=to,value=f", AngleUnit::kRadians), &s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(s.names_from_comment);
  EXPECT_FALSE(s.header_row);
  EXPECT_EQ(s.delimiter, ' ');
  EXPECT_EQ(d[0].samples.inputs(), (alta::stream::SampleArray{0.1, 0, 0.2, 0, 0.3, 0, 0.4, 0}));
  EXPECT_EQ(d[0].samples.values(), (alta::stream::SampleArray{3, 5}));
}

// A lab's in-plane measurement: theta_o = -30 at phi_o = 0 is the view
// at 30 degrees on the far side, (30 deg, 180 deg); theta_i = -0.001 the
// light just past the normal.
TEST(Table, ReadsNegativePolarAnglesAsTheDirectionsTheyMean) {
  TableReadSummary s;
  const auto d =
      read("ti;to;f\n30;-30;2\n-0.001;10;1\n", spherical("theta_i=ti,theta_o=to,value=f"), &s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(s.flipped, 2u);
  EXPECT_EQ(s.delimiter, ';');
  const auto& in = d[0].samples.inputs();
  ASSERT_EQ(in.size(), 8u);
  EXPECT_DOUBLE_EQ(in[0], 30 * kDeg);
  EXPECT_EQ(in[1], 0);
  EXPECT_DOUBLE_EQ(in[2], 30 * kDeg);
  EXPECT_DOUBLE_EQ(in[3], std::numbers::pi);
  EXPECT_DOUBLE_EQ(in[4], 0.001 * kDeg);
  EXPECT_DOUBLE_EQ(in[5], std::numbers::pi);
  // An azimuth past a turn comes back into [0, 2 pi).
  const auto e =
      read("ti,pi,to,f\n-10,270,5,1\n", spherical("theta_i=ti,phi_i=pi,theta_o=to,value=f"));
  EXPECT_DOUBLE_EQ(e[0].samples.inputs()[1], 90 * kDeg);
}

TEST(Table, SplitsOrSelectsByWavelength) {
  const std::string table = "ti,to,lambda_um,r\n0,10,0.633,0.5\n0,20,0.532,0.25\n0,30,0.633,0.75\n";
  TableReadOptions o = spherical("theta_i=ti,theta_o=to,value=r,lambda=lambda_um");
  o.lambda_to_nm = 1000;
  TableReadSummary s;
  const auto d = read(table, o, &s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(s.wavelengths, (std::vector<double>{633, 532}));
  EXPECT_EQ(d[0].header.output_kind, param::OutputKind::kSpectral);
  EXPECT_EQ(d[0].header.wavelengths, (std::vector<double>{633}));
  EXPECT_EQ(d[0].samples.values(), (alta::stream::SampleArray{0.5, 0.75}));
  EXPECT_EQ(d[1].header.wavelengths, (std::vector<double>{532}));
  EXPECT_EQ(d[1].samples.values(), (alta::stream::SampleArray{0.25}));
  o.select = {{"lambda", "0.6330"}};
  const auto one = read(table, o, &s);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(s.selected, 2u);
  EXPECT_EQ(one[0].header.wavelengths, (std::vector<double>{633}));
  // Any column selects, as text when it is not a number.
  TableReadOptions p = spherical("theta_i=1,theta_o=2,value=4");
  p.select = {{"3", "s"}};
  const auto pol = read("0,10,s,1\n0,10,p,2\n0,20,s,3\n", p);
  ASSERT_EQ(pol.size(), 1u);
  EXPECT_EQ(pol[0].samples.values(), (alta::stream::SampleArray{1, 3}));
}

TEST(Table, ReadsAnyParametrizationsCoordinatesAndSeveralChannels) {
  TableReadOptions o;
  o.parametrization = param::Parametrization::kRusinThTdPd;
  parse_table_columns("theta_h=1,theta_d=2,phi_d=3,value=4-6", o);
  o.angle_unit = AngleUnit::kRadians;
  o.kind = param::OutputKind::kRgb;
  const auto d = read("0.1\t0.2\t1.5\t1\t2\t3\n", o);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].header.parametrization, param::Parametrization::kRusinThTdPd);
  EXPECT_EQ(d[0].header.output_kind, param::OutputKind::kRgb);
  EXPECT_EQ(d[0].samples.inputs(), (alta::stream::SampleArray{0.1, 0.2, 1.5}));
  EXPECT_EQ(d[0].samples.values(), (alta::stream::SampleArray{1, 2, 3}));
  // Spectral values named by their wavelengths.
  TableReadOptions w = spherical("theta_i=1,theta_o=2,value=3-4");
  w.kind = param::OutputKind::kSpectral;
  const auto sp = read("ti,to,400nm,410 nm\n0,10,0.1,0.2\n", w);
  EXPECT_EQ(sp[0].header.wavelengths, (std::vector<double>{400, 410}));
}

// Standard deviation columns make each sample's interval value +- sigma,
// per channel and per wavelength's dataset; a negative sigma, or a count
// of sigma columns other than the values', is refused.
TEST(Table, ReadsStandardDeviationsAsSymmetricIntervals) {
  TableReadOptions rgb;
  rgb.parametrization = param::Parametrization::kRusinThTdPd;
  parse_table_columns("theta_h=1,theta_d=2,phi_d=3,value=4-6,sigma=7-9", rgb);
  rgb.angle_unit = AngleUnit::kRadians;
  rgb.kind = param::OutputKind::kRgb;
  TableReadSummary s;
  const auto d = read("0.1 0.2 1.5 1 2 3 0.1 0.25 0\n", rgb, &s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].header.confidence, stream::Confidence::kSymmetric);
  EXPECT_EQ(d[0].samples.lower(), (alta::stream::SampleArray{0.9, 1.75, 3}));
  EXPECT_EQ(d[0].samples.upper(), (alta::stream::SampleArray{1.1, 2.25, 3}));
  EXPECT_EQ(s.mapping.back(), "sigma=9");
  TableReadOptions o = spherical("theta_i=ti,theta_o=to,value=r,sigma=dr,lambda=nm");
  const auto w = read("ti,to,nm,r,dr\n0,10,633,0.5,0.01\n0,20,532,0.25,0.02\n", o);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].header.confidence, stream::Confidence::kSymmetric);
  EXPECT_EQ(w[1].samples.lower(), (alta::stream::SampleArray{0.23}));
  EXPECT_EQ(w[1].samples.upper(), (alta::stream::SampleArray{0.27}));
  EXPECT_CONTAINS(error_of("0,10,1,-0.5\n", spherical("theta_i=1,theta_o=2,value=3,sigma=4")),
                  "line 1: field 4 (sigma) '-0.5' is negative, and a standard deviation is not");
  EXPECT_CONTAINS(error_of("0,10,1,0,1e308\n", spherical("theta_i=1,theta_o=2,value=5,sigma=5")),
                  "the value +- its sigma (field 5) is beyond the range of double precision");
  TableReadOptions two = rgb;
  two.sigmas.pop_back();
  EXPECT_CONTAINS(error_of("0.1 0.2 1.5 1 2 3 0.1 0.25 0\n", two),
                  "2 sigma columns for 3 value columns: give one per value, in the same order");
}

TEST(Table, RefusesOptionsTheTableDoesNotFit) {
  const std::string t = "ti,to,f\n0,10,1\n";
  EXPECT_CONTAINS(error_of(t, spherical("theta_i=ti,theta_o=x,value=f")),
                  "theta_v is column 'x', but the table has no such column; its columns are "
                  "'ti', 'to', 'f'");
  EXPECT_CONTAINS(error_of(t, spherical("theta_i=1,theta_o=2,value=7")),
                  "value is column 7, but the table has 3 columns");
  EXPECT_CONTAINS(error_of("0,10,1\n", spherical("theta_i=ti,theta_o=2,value=3")),
                  "the table names no columns (no header row)");
  TableReadOptions no_unit = spherical("theta_i=1,theta_o=2,value=3");
  no_unit.angle_unit.reset();
  EXPECT_CONTAINS(error_of(t, no_unit), "a table does not say its angles' unit");
  EXPECT_CONTAINS(error_of(t, spherical("theta_i=1,value=3")), "no column for theta_v");
  EXPECT_CONTAINS(error_of(t, spherical("theta_i=1,theta_o=2")), "no value column");
  TableReadOptions rgb = spherical("theta_i=1,theta_o=2,value=3");
  rgb.kind = param::OutputKind::kRgb;
  EXPECT_CONTAINS(error_of(t, rgb), "rgb values take 3 value columns, not 1");
  TableReadOptions o;
  EXPECT_THROW(parse_table_columns("theta_x=1", o), UsageError);
  EXPECT_THROW(parse_table_columns("theta_i", o), UsageError);
  EXPECT_THROW(parse_table_columns("theta_i=1,theta_l=2", o), UsageError);
  EXPECT_THROW(parse_table_columns("value=3-1", o), UsageError);
}

TEST(Table, NamesTheLineAndFieldOfABadRow) {
  const auto o = spherical("theta_i=1,theta_o=2,value=3");
  EXPECT_CONTAINS(error_of("ti,to,f\n0,10,1\n0,10\n", o),
                  "lab.csv line 3 has 2 fields, but the table has 3 columns (fields separated by "
                  "commas)");
  EXPECT_CONTAINS(error_of("ti,to,f\n0,10,x1\n", o),
                  "line 2: field 3 (value) 'x1' is not a number");
  EXPECT_CONTAINS(error_of("ti,to,f\n0,nan,1\n", o),
                  "line 2: field 2 (theta_v) 'nan' is not a finite number");
  EXPECT_CONTAINS(error_of("ti,to,f\n0,10,1e999\n", o), "'1e999' is out of range");
  EXPECT_CONTAINS(error_of("ti,to,f\n0,\"10,1\n", o),
                  "line 2: a quoted field has no closing quote");
  EXPECT_CONTAINS(error_of("", o), "lab.csv is empty");
  EXPECT_CONTAINS(error_of("# only\n\n", o), "holds no rows");
  EXPECT_CONTAINS(error_of("ti,to,f\n", o), "has a header row but no rows");
  TableReadOptions sel = o;
  sel.select = {{"3", "9"}};
  EXPECT_CONTAINS(error_of("ti,to,f\n0,10,1\n", sel), "no row of 1 is selected");
  TableReadOptions l = spherical("theta_i=1,theta_o=2,value=3,lambda=4");
  EXPECT_CONTAINS(error_of("0,10,1,-5\n", l), "(lambda) '-5' is not a positive wavelength");
  // An empty field is not a header: the row is data, and refused where it
  // is needed.
  EXPECT_CONTAINS(error_of("0,,1\n", o), "line 1: field 2 (theta_v) '' is not a number");
}

// Nothing reaches the sink before the first row: a table without rows
// leaves no dataset half-begun downstream.
TEST(Table, BeginsNoDatasetWithoutARow) {
  TempFile f("lab.csv");
  f.write("ti,to,f\n");
  SampleCollector c;
  EXPECT_THROW(read_table(f.path(), c, spherical("theta_i=1,theta_o=2,value=3")), DataError);
  EXPECT_TRUE(c.datasets().empty());
}

}  // namespace
}  // namespace alta::io
