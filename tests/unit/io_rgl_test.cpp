#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "alta/error.h"
#include "alta/io/rgl.h"
#include "alta/io/tensor_file.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sink.h"
#include "test_util.h"

namespace alta::io {
namespace {

constexpr double kPi = std::numbers::pi;
using stream::SampleCollector;
using test::TempFile;

// --- Writing tensor files, for the tests --------------------------------------

struct Field {
  std::string name;
  TensorType type;
  std::vector<std::uint64_t> shape;
  std::string data;  // the elements' bytes
};

std::string floats(const std::vector<double>& v) {
  std::string s;
  for (double d : v) {
    const auto f = static_cast<float>(d);
    s.append(reinterpret_cast<const char*>(&f), sizeof f);
  }
  return s;
}

void put(std::string& s, std::uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) s += static_cast<char>(v >> (8 * k) & 0xff);
}

// The layout the format describes: the magic, version 1.0, the table of
// fields, then each field's data at an offset rounded up to 8 bytes.
std::string tensor_file(const std::vector<Field>& fields) {
  std::size_t table = 12 + 2 + 4;
  for (const auto& f : fields) table += 2 + f.name.size() + 2 + 1 + 8 + 8 * f.shape.size();
  std::string head("tensor_file", 12), body;
  head += '\x01';
  head += '\x00';
  put(head, fields.size(), 4);
  std::size_t at = (table + 7) / 8 * 8;
  for (const auto& f : fields) {
    put(head, f.name.size(), 2);
    head += f.name;
    put(head, f.shape.size(), 2);
    put(head, static_cast<std::uint64_t>(f.type), 1);
    put(head, at, 8);
    for (auto n : f.shape) put(head, n, 8);
    body.resize(at - table, '\0');
    body += f.data;
    at = table + body.size();
    at = (at + 7) / 8 * 8;
  }
  return head + body;
}

TensorFile parsed(const std::string& bytes) {
  return TensorFile::parse("test.bsdf", std::vector<unsigned char>(bytes.begin(), bytes.end()));
}

template <class F>
std::string data_error(F&& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no DataError";
  return "";
}

// A synthetic isotropic material: theta_i nodes 0, pi/4, pi/2; one phi_i;
// a W x H value grid; the tables given, constant where not.
struct Material {
  std::vector<double> theta_i{0, kPi / 4, kPi / 2};
  std::vector<double> phi_i{0};
  std::size_t w = 5, h = 4;    // value grid
  std::size_t vw = 6, vh = 3;  // vndf grid
  double ndf = 2, sigma = 0.5;
  bool jacobian = true;
  // The vndf's density and the rgb values, as functions of the grid point.
  std::function<double(double x, double y)> vndf = [](double, double) { return 1.0; };
  std::function<double(std::size_t node, int c, double x, double y)> rgb =
      [](std::size_t, int c, double, double) { return 0.1 * (c + 1); };
  std::string mask;  // valid bytes, or none

  std::vector<Field> fields() const {
    const std::size_t np = phi_i.size(), nt = theta_i.size();
    std::vector<double> v, r, l;
    for (std::size_t n = 0; n < np * nt; ++n)
      for (std::size_t j = 0; j < vh; ++j)
        for (std::size_t i = 0; i < vw; ++i)
          v.push_back(vndf(double(i) / double(vw - 1), double(j) / double(vh - 1)));
    for (std::size_t n = 0; n < np * nt; ++n) {
      for (int c = 0; c < 3; ++c)
        for (std::size_t j = 0; j < h; ++j)
          for (std::size_t i = 0; i < w; ++i)
            r.push_back(rgb(n, c, double(i) / double(w - 1), double(j) / double(h - 1)));
      for (std::size_t j = 0; j < h; ++j)
        for (std::size_t i = 0; i < w; ++i) l.push_back(0.5);
    }
    std::vector<Field> f = {
        {"description", TensorType::kUInt8, {9}, "synthetic"},
        {"phi_i", TensorType::kFloat32, {np}, floats(phi_i)},
        {"theta_i", TensorType::kFloat32, {nt}, floats(theta_i)},
        {"sigma", TensorType::kFloat32, {2, 8}, floats(std::vector<double>(16, sigma))},
        {"ndf", TensorType::kFloat32, {2, 8}, floats(std::vector<double>(16, ndf))},
        {"vndf", TensorType::kFloat32, {np, nt, vh, vw}, floats(v)},
        {"luminance", TensorType::kFloat32, {np, nt, h, w}, floats(l)},
        {"rgb", TensorType::kFloat32, {np, nt, 3, h, w}, floats(r)},
        {"jacobian", TensorType::kUInt8, {1}, std::string(1, jacobian ? '\1' : '\0')},
    };
    if (!mask.empty()) f.push_back({"valid", TensorType::kUInt8, {mask.size()}, mask});
    return f;
  }
  std::string bytes() const { return tensor_file(fields()); }
};

std::array<double, 3> direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// --- The container ------------------------------------------------------------

TEST(TensorFile, ReadsTheTableOfFields) {
  const auto f = parsed(Material().bytes());
  EXPECT_EQ(f.version_major(), 1);
  EXPECT_EQ(f.version_minor(), 0);
  ASSERT_EQ(f.fields().size(), 9u);
  const auto& rgb = f.field("rgb");
  EXPECT_EQ(rgb.type, TensorType::kFloat32);
  EXPECT_EQ(rgb.shape, (std::vector<std::uint64_t>{1, 3, 3, 4, 5}));
  EXPECT_EQ(rgb.elements, 180u);
  EXPECT_EQ(rgb.offset % 8, 0u);
  const auto theta = f.values(f.field("theta_i"), TensorType::kFloat32);
  EXPECT_EQ(theta, (std::vector<double>{0, float(kPi / 4), float(kPi / 2)}));
  EXPECT_EQ(f.bytes(f.field("description")), "synthetic");
  EXPECT_EQ(f.find("spectra"), nullptr);
}

TEST(TensorFile, RefusesBadContainers) {
  const std::string good = Material().bytes();
  EXPECT_NE(data_error([&] { parsed("tensor_fil"); }).find("does not start with"),
            std::string::npos);
  std::string v2 = good;
  v2[12] = 2;
  EXPECT_NE(data_error([&] { parsed(v2); }).find("version 2.0; alta reads version 1"),
            std::string::npos);
  std::string count = good;
  count[14] = count[15] = count[16] = count[17] = '\xff';
  EXPECT_NE(data_error([&] { parsed(count); }).find("says it holds 4294967295 fields"),
            std::string::npos);
  // Every cut of the file inside its table or its data: a truncation,
  // named, never a read past the end.
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::string m = data_error([&] { parsed(good.substr(0, n)); });
    EXPECT_TRUE(m.find("truncated tensor file?") != std::string::npos ||
                m.find("does not start with") != std::string::npos)
        << n << ": " << m;
  }
}

// A finding of fuzz_rgl: an empty regular file was read into a null buffer.
TEST(TensorFile, EmptyFileIsNamed) {
  TempFile f("empty.bsdf");
  f.write("");
  EXPECT_NE(data_error([&] { TensorFile::read(f.path()); }).find("is empty"), std::string::npos);
  SampleCollector c;
  EXPECT_NE(data_error([&] { read_rgl(f.path(), c); }).find("is empty"), std::string::npos);
}

TEST(TensorFile, RefusesHostileFields) {
  const auto with = [](Field f) { return tensor_file({std::move(f)}); };
  EXPECT_NE(data_error([&] {
              parsed(with({"x", TensorType::kInvalid, {1}, "\1"}));
            }).find("field 1 of 1 'x' has element type 0"),
            std::string::npos);
  std::string bad_type = with({"x", TensorType::kUInt8, {1}, "\1"});
  bad_type[12 + 2 + 4 + 2 + 1 + 2] = 12;
  EXPECT_NE(data_error([&] { parsed(bad_type); }).find("has element type 12"), std::string::npos);
  // Shapes whose product overflows, or whose data would lie far beyond
  // the file: refused from the table, before anything is allocated.
  EXPECT_NE(data_error([&] {
              parsed(with({"x", TensorType::kFloat64, {1ull << 32, 1ull << 32}, ""}));
            }).find("more elements than any file holds"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              parsed(with({"x", TensorType::kFloat32, {1ull << 40}, ""}));
            }).find("ends beyond the file's"),
            std::string::npos);
  std::string offset = with({"x", TensorType::kUInt8, {1}, "\1"});
  offset[12 + 2 + 4 + 2 + 1 + 2 + 1 + 7] = '\x7f';
  EXPECT_NE(data_error([&] { parsed(offset); }).find("ends beyond the file's"), std::string::npos);
  EXPECT_NE(data_error([&] {
              parsed(tensor_file(
                  {{"x", TensorType::kUInt8, {1}, "\1"}, {"x", TensorType::kUInt8, {1}, "\1"}}));
            }).find("has the name of an earlier field"),
            std::string::npos);
  std::string dims = with({"x", TensorType::kUInt8, {1}, "\1"});
  dims[12 + 2 + 4 + 2 + 1] = '\x40';
  EXPECT_NE(data_error([&] { parsed(dims); }).find("has 64 dimensions"), std::string::npos);
}

// --- The BSDF's checks ----------------------------------------------------------

TEST(Rgl, NamesTheFieldThatIsWrong) {
  auto without = [](const char* name) {
    auto f = Material().fields();
    std::erase_if(f, [&](const Field& x) { return x.name == name; });
    return tensor_file(f);
  };
  for (const char* name : {"theta_i", "phi_i", "ndf", "sigma", "vndf", "jacobian"})
    EXPECT_NE(data_error([&] {
                RglBsdf(parsed(without(name)));
              }).find("has no field '" + std::string(name) + "'"),
              std::string::npos)
        << name;
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(Material().bytes()), RglValues::kSpectral);
            }).find("has no field 'spectra'"),
            std::string::npos);

  auto changed = [](const char* name, auto&& change) {
    auto f = Material().fields();
    for (auto& x : f)
      if (x.name == name) change(x);
    return tensor_file(f);
  };
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed("theta_i", [](Field& x) { x.type = TensorType::kInt32; })));
            }).find("field 'theta_i' holds int32 elements, not float32 ones"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed("rgb", [](Field& x) {
                const float nan = std::numeric_limits<float>::quiet_NaN();
                std::memcpy(x.data.data() + 4 * 7, &nan, 4);
              })));
            }).find("field 'rgb' element 7 (at 0, 0, 0, 1, 2) is nan, not a finite number"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed("vndf", [](Field& x) { x.shape[1] = 2; })));
            }).find("field 'vndf' has shape 1 x 2 x 3 x 6; its dimension 2 must be 3"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed("vndf", [](Field& x) {
                x.data = floats(std::vector<double>(x.data.size() / 4, 0.0));
              })));
            }).find("field 'vndf' is zero everywhere at phi_i 0, theta_i 0"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed(
                  "sigma", [](Field& x) { x.data = floats(std::vector<double>(16, 0.0)); })));
            }).find("a projected area is positive"),
            std::string::npos);
  EXPECT_NE(data_error([&] {
              RglBsdf(parsed(changed("theta_i", [](Field& x) { x.data = floats({0, 1, 0.5}); })));
            }).find("the nodes must increase"),
            std::string::npos);
  Material m;
  m.mask = std::string(3, '\0');  // 60 grid points need 8 bytes
  EXPECT_NE(data_error([&] { RglBsdf(parsed(m.bytes())); }).find("is 8 uint8"), std::string::npos);
}

// --- Evaluation against what the parameterization says -----------------------

// With a uniform vndf the warp is the identity: the value grid is indexed
// by u_m = (sqrt(2 theta_h / pi), (phi_h - phi_i + pi) / 2 pi) itself, so
// a table linear in u.x gives (a + b u.x) D / (4 sigma cos theta_o).
TEST(Rgl, UniformWarpIndexesTheGridByTheHalfVector) {
  Material m;
  m.rgb = [](std::size_t, int c, double x, double y) { return 0.2 + c + 0.5 * x + 0.25 * y; };
  const RglBsdf f(parsed(m.bytes()));
  EXPECT_TRUE(f.isotropic());
  EXPECT_EQ(f.channels(), 3);
  EXPECT_EQ(f.description(), "synthetic");
  const double wi_t = 0.3, wo_t = 0.9, dphi = 2.0;
  const auto wi = direction(wi_t, 0.4), wo = direction(wo_t, 0.4 + dphi);
  double h[3] = {wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]};
  const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double theta_h = std::acos(h[2] / len);
  const double phi_h = std::atan2(h[1], h[0]) - 0.4;
  const double ux = std::sqrt(2 * theta_h / kPi), uy = (phi_h + kPi) / (2 * kPi);
  double out[3];
  f.eval(wi.data(), wo.data(), out);
  for (int c = 0; c < 3; ++c) {
    const double table = 0.2 + c + 0.5 * ux + 0.25 * uy;
    EXPECT_NEAR(out[c], table * 2 / (4 * 0.5 * std::cos(wo_t)), 1e-6) << c;
  }
  // Without the jacobian flag the table is f cos theta_o itself.
  m.jacobian = false;
  const RglBsdf g(parsed(m.bytes()));
  g.eval(wi.data(), wo.data(), out);
  EXPECT_NEAR(out[0], (0.2 + 0.5 * ux + 0.25 * uy) / std::cos(wo_t), 1e-6);
  // Below the horizon, nothing.
  const auto below = direction(1.7, 0.0);
  g.eval(wi.data(), below.data(), out);
  EXPECT_EQ(out[0], 0);
  g.eval(below.data(), wo.data(), out);
  EXPECT_EQ(out[0], 0);
}

// A vndf density 1 + x: its normalized distribution along x is
// (u + u^2 / 2) / 1.5, so a value table equal to the grid's x returns that.
TEST(Rgl, WarpInvertsTheVndfsDistribution) {
  Material m;
  m.vndf = [](double x, double) { return 1 + x; };
  m.rgb = [](std::size_t, int, double x, double) { return x; };
  m.w = 41;
  m.jacobian = false;
  const RglBsdf f(parsed(m.bytes()));
  const auto wi = direction(0, 0);
  for (double theta_o : {0.1, 0.5, 1.0, 1.4}) {
    const auto wo = direction(theta_o, 1.0);
    const double u = std::sqrt(2 * (theta_o / 2) / kPi);
    double out[3];
    f.eval(wi.data(), wo.data(), out);
    // The value grid's bilinear interpolant of x is x itself.
    EXPECT_NEAR(out[0] * std::cos(theta_o), (u + u * u / 2) / 1.5, 1e-6) << theta_o;
  }
}

// Between theta_i nodes the tables blend linearly.
TEST(Rgl, IncidentNodesBlendLinearly) {
  Material m;
  m.rgb = [](std::size_t node, int, double, double) { return 1.0 + node; };
  m.jacobian = false;
  const RglBsdf f(parsed(m.bytes()));
  const auto wo = direction(0.2, 0.0);
  for (double t : {0.0, 0.2, kPi / 4, 1.0}) {
    const auto wi = direction(t, 0.0);
    double out[3];
    f.eval(wi.data(), wo.data(), out);
    const double node = t / float(kPi / 4);
    EXPECT_NEAR(out[0] * std::cos(0.2), 1 + node, 1e-6) << t;
  }
}

// An anisotropic file over half the circle: phi_i nodes -pi, -pi/2, 0,
// values 1, 2, 3; directions elsewhere are turned by pi into that half.
TEST(Rgl, AnisotropicHalfCircleIsFolded) {
  Material m;
  m.phi_i = {-kPi, -kPi / 2, 0};
  m.rgb = [](std::size_t node, int, double, double) { return 1.0 + double(node / 3); };
  m.jacobian = false;
  const RglBsdf f(parsed(m.bytes()));
  EXPECT_FALSE(f.isotropic());
  EXPECT_EQ(f.reduction(), 2);
  const double t = kPi / 4;  // on a theta_i node
  for (auto [phi, expected] : std::vector<std::pair<double, double>>{
           {-kPi / 2, 2}, {kPi / 2, 2}, {-kPi / 4, 2.5}, {3 * kPi / 4, 2.5}, {-3 * kPi / 4, 1.5}}) {
    const auto wi = direction(t, phi), wo = direction(0.3, phi + 1);
    double out[3];
    f.eval(wi.data(), wo.data(), out);
    EXPECT_NEAR(out[0] * std::cos(0.3), expected, 1e-6) << phi;
  }
}

// --- The measured samples ---------------------------------------------------------

// With a uniform vndf, grid point (x, y) of the value grid is the half
// vector at theta_h = u.x^2 pi / 2, phi_h = phi_i + (2 u.y - 1) pi.
TEST(Rgl, MeasurementsAreTheWarpedGridPoints) {
  Material m;
  m.rgb = [](std::size_t node, int c, double x, double y) { return node + c + x + 10 * y; };
  const RglBsdf f(parsed(m.bytes()));
  double value[3];
  for (int b = 0; b < 3; ++b)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x) {
        const auto r = f.measurement(0, b, x, y, value);
        const double ux = x / 4.0, uy = y / 3.0;
        const double theta_h = ux * ux * kPi / 2, phi_h = (2 * uy - 1) * kPi;
        const auto wi = direction(float(m.theta_i[b]), 0), hv = direction(theta_h, phi_h);
        const double d = 2 * (wi[0] * hv[0] + wi[1] * hv[1] + wi[2] * hv[2]);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(r.wi[k], wi[k], 1e-12);
          EXPECT_NEAR(r.wo[k], d * hv[k] - wi[k], 1e-9) << b << " " << x << " " << y;
        }
        if (std::abs(r.wo[2]) < 1e-6) continue;
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(value[c], float(b + c + ux + 10 * uy) * 2 / (4 * 0.5 * r.wo[2]),
                      1e-5 * std::abs(value[c]));
        EXPECT_FALSE(r.mask_bit.has_value());
      }
}

// The mask's bits, most significant first, read as-is or inverted as the
// data say, and the samples read_rgl writes.
TEST(Rgl, ValidMaskOrientationIsToldFromTheData) {
  Material m;
  const RglBsdf plain(parsed(m.bytes()));
  // Which grid points (of the 3 x 4 x 5) face above the horizon.
  std::vector<bool> above;
  double value[3];
  for (int b = 0; b < 3; ++b)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x)
        above.push_back(plain.measurement(0, b, x, y, value).wo[2] > 1e-4);
  const auto mask = [&](bool set_where_above) {
    std::string bytes(8, '\0');
    for (std::size_t i = 0; i < above.size(); ++i)
      if (above[i] == set_where_above) bytes[i / 8] |= static_cast<char>(0x80 >> (i % 8));
    return bytes;
  };
  const auto n_above = static_cast<std::size_t>(std::count(above.begin(), above.end(), true));
  std::size_t first_above = 0;
  while (!above[first_above]) ++first_above;
  TempFile file("m.bsdf");
  for (bool inverted : {false, true}) {
    // One point above the horizon is masked out, in either orientation.
    m.mask = mask(!inverted);
    m.mask[first_above / 8] ^= static_cast<char>(0x80 >> (first_above % 8));
    file.write(m.bytes());
    SampleCollector c;
    const auto s = read_rgl(file.path(), c);
    EXPECT_EQ(s.mask_reading, inverted ? RglValidMask::kInverted : RglValidMask::kAsIs);
    EXPECT_EQ(s.samples, n_above - 1) << inverted;
    EXPECT_EQ(s.masked, 1u);
    EXPECT_EQ(s.below_horizon, above.size() - n_above);
    ASSERT_EQ(c.datasets().size(), 1u);
    const auto& d = c.datasets()[0];
    EXPECT_EQ(d.header.parametrization, param::Parametrization::kSphericalTlPlTvPv);
    EXPECT_EQ(d.samples.size(), n_above - 1);
    EXPECT_EQ(*d.header.find_metadata("SAMPLE"), "\"m\"");
    EXPECT_EQ(*d.header.find_metadata("DESCRIPTION"), "\"synthetic\"");
    // Read the other way round on request, the mask keeps the other points.
    SampleCollector other;
    const auto t =
        read_rgl(file.path(), other,
                 {RglValues::kAuto, inverted ? RglValidMask::kAsIs : RglValidMask::kInverted});
    EXPECT_EQ(t.samples, 1u);
    SampleCollector all;
    EXPECT_EQ(read_rgl(file.path(), all, {RglValues::kAuto, RglValidMask::kIgnore}).samples,
              n_above);
  }
}

TEST(Rgl, LuminanceAndSpectralValues) {
  Material m;
  auto f = m.fields();
  std::vector<double> spectra;
  for (std::size_t n = 0; n < 3; ++n)
    for (int k = 0; k < 4; ++k)
      for (std::size_t i = 0; i < 20; ++i) spectra.push_back(0.1 * (k + 1));
  f.push_back({"wavelengths", TensorType::kFloat32, {4}, floats({400, 500, 600, 700})});
  f.push_back({"spectra", TensorType::kFloat32, {1, 3, 4, 4, 5}, floats(spectra)});
  const auto file = parsed(tensor_file(f));
  const RglBsdf s(file, RglValues::kSpectral);
  EXPECT_EQ(s.output_kind(), param::OutputKind::kSpectral);
  EXPECT_EQ(s.wavelengths(), (std::vector<double>{400, 500, 600, 700}));
  const RglBsdf l(file, RglValues::kLuminance);
  EXPECT_EQ(l.channels(), 1);
  const auto wi = direction(0.2, 0), wo = direction(0.4, 2);
  double sv[4], lv[1];
  s.eval(wi.data(), wo.data(), sv);
  l.eval(wi.data(), wo.data(), lv);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(sv[k], float(0.1 * (k + 1)) / std::cos(0.4), 1e-6);
  EXPECT_NEAR(lv[0], 0.5 / std::cos(0.4), 1e-6);
  EXPECT_EQ(rgl_header(s, "a/b.bsdf").wavelengths.size(), 4u);
}

// --- The database's files (../shared/data/rgl) ------------------------------------

std::string shared_rgl(const std::string& name) {
  return std::string(ALTA_SHARED_DATA) + "/rgl/" + name;
}

TEST(Rgl, DatabaseFilesFieldTables) {
  for (const char* name : {"paper_white_rgb.bsdf", "vch_golden_yellow_rgb.bsdf"}) {
    if (!std::filesystem::exists(shared_rgl(name))) GTEST_SKIP() << "no shared data";
    const auto f = TensorFile::read(shared_rgl(name));
    std::vector<std::string> names;
    for (const auto& x : f.fields()) names.push_back(x.name);
    EXPECT_EQ(names,
              (std::vector<std::string>{"version", "description", "phi_i", "theta_i", "sigma",
                                        "ndf", "vndf", "luminance", "rgb", "jacobian", "valid"}));
    EXPECT_EQ(f.field("vndf").shape, (std::vector<std::uint64_t>{1, 8, 128, 128}));
    EXPECT_EQ(f.field("rgb").shape, (std::vector<std::uint64_t>{1, 8, 3, 32, 32}));
    EXPECT_EQ(f.field("ndf").shape, (std::vector<std::uint64_t>{2, 128}));
    EXPECT_EQ(f.field("valid").shape, (std::vector<std::uint64_t>{1024}));
    EXPECT_EQ(f.field("valid").type, TensorType::kUInt8);
    EXPECT_EQ(f.values(f.field("version"), TensorType::kUInt32), (std::vector<double>{1, 0}));
  }
}

// Both published files' masks are inverted; every measurement evaluates
// back to its own value (away from the grid's degenerate edges: column 0
// is the one half vector along the normal, rows 0 and H - 1 the same
// azimuth); the white paper reflects most of the light, not more.
TEST(Rgl, DatabaseFilesAreConsistent) {
  for (const char* name : {"paper_white_rgb.bsdf", "vch_golden_yellow_rgb.bsdf"}) {
    if (!std::filesystem::exists(shared_rgl(name))) GTEST_SKIP() << "no shared data";
    SampleCollector c;
    const auto s = read_rgl(shared_rgl(name), c);
    EXPECT_EQ(s.mask_reading, RglValidMask::kInverted) << name;
    EXPECT_EQ(s.mask_as_is_votes, 0u);
    EXPECT_GT(s.mask_inverted_votes, 8000u);
    const RglBsdf f(TensorFile::read(shared_rgl(name)));
    double value[3], back[3];
    for (int b = 0; b < 7; ++b)
      for (int y = 1; y < 31; ++y)
        for (int x = 1; x < 32; ++x) {
          const auto r = f.measurement(0, b, x, y, value);
          if (!(r.wo[2] > 1e-3)) continue;
          f.eval(r.wi, r.wo, back);
          for (int k = 0; k < 3; ++k)
            ASSERT_NEAR(back[k], value[k], 1e-9 * std::max(1.0, std::abs(value[k])))
                << name << " " << b << " " << x << " " << y;
        }
    // Albedo at normal incidence, by the midpoint rule over the hemisphere.
    const auto wi = direction(0, 0);
    double albedo[3] = {0, 0, 0};
    const int n = 200;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double t = (i + 0.5) * (kPi / 2) / n, p = (j + 0.5) * kPi / n;
        const auto wo = direction(t, p);
        f.eval(wi.data(), wo.data(), value);
        for (int k = 0; k < 3; ++k)
          albedo[k] += value[k] * std::cos(t) * std::sin(t) * (kPi / 2 / n) * (kPi / n);
      }
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(albedo[k], 1.0) << name;
      EXPECT_GT(albedo[k], 0.0) << name;
    }
    if (std::string(name) == "paper_white_rgb.bsdf") {
      for (int k = 0; k < 3; ++k) EXPECT_GT(albedo[k], 0.6) << k;
    }
  }
}

}  // namespace
}  // namespace alta::io
