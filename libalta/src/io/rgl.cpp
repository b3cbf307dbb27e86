#include "alta/io/rgl.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "alta/error.h"
#include "alta/io/number_format.h"
#include "io/input_file.h"

namespace alta::io {
namespace {

constexpr double kPi = std::numbers::pi;
// Grid points whose outgoing direction is nearer the horizon than this (in
// cos theta_o) are the ones the warp puts on the edge of the visible
// hemisphere, up to rounding: they do not vote on which way round the valid
// mask is (the file's own bits go either way there), and are not written,
// since dividing the tensor's f cos theta_o by a cosine of 1e-8 gives
// nothing a measurement of f could. eval() gives zero there, for the same
// reason.
constexpr double kHorizonSlack = 1e-4;
// theta_i nodes may exceed pi / 2 by the rounding of pi / 2 to float32.
constexpr double kAngleSlack = 1e-6;

// The weights of the incident nodes around (phi_i, theta_i): up to four
// (node index, weight) pairs, linear in each parameter that has more than
// one node and clamped to the nodes' range.
struct Weights {
  int n = 0;
  std::array<std::size_t, 4> node{};
  std::array<double, 4> w{};
};

// Where p falls among increasing nodes: the interval [k, k + 1] and the
// weight of k + 1 in it.
void locate(const std::vector<double>& nodes, double p, std::size_t& k, double& t) {
  if (nodes.size() == 1) {
    k = 0;
    t = 0;
    return;
  }
  const auto it = std::lower_bound(nodes.begin() + 1, nodes.end() - 1, p);
  k = static_cast<std::size_t>(it - nodes.begin()) - 1;
  t = std::clamp((p - nodes[k]) / (nodes[k + 1] - nodes[k]), 0.0, 1.0);
}

// A table of the format over the unit square: for each incident node (and
// channel), a grid of width x height values at u = (i / (width - 1),
// j / (height - 1)), row-major in j. A warp (the vndf) also keeps, per
// node, each row's running integral (the conditional distribution) and the
// running integral of the rows' totals (the marginal), the density
// normalized so that its bilinear interpolant integrates to 1 over the
// grid's cells; evaluating and inverting it then blends the nodes' normalized
// densities and distributions with the weights, as the format's readers do.
class Table {
 public:
  Table() = default;
  Table(std::vector<double> data, std::size_t width, std::size_t height, std::size_t channels,
        bool warp)
      : w_(width), h_(height), channels_(channels), data_(std::move(data)) {
    if (!warp) return;
    const std::size_t cells = w_ * h_, slices = data_.size() / cells;
    conditional_.resize(data_.size());
    marginal_.resize(slices * h_);
    for (std::size_t s = 0; s < slices; ++s) {
      double* d = data_.data() + s * cells;
      double* c = conditional_.data() + s * cells;
      double* m = marginal_.data() + s * h_;
      for (std::size_t j = 0; j < h_; ++j) {
        double sum = 0;
        c[j * w_] = 0;
        for (std::size_t i = 0; i + 1 < w_; ++i) {
          sum += 0.5 * (d[j * w_ + i] + d[j * w_ + i + 1]);
          c[j * w_ + i + 1] = sum;
        }
      }
      double sum = 0;
      m[0] = 0;
      for (std::size_t j = 0; j + 1 < h_; ++j) {
        sum += 0.5 * (c[j * w_ + w_ - 1] + c[(j + 1) * w_ + w_ - 1]);
        m[j + 1] = sum;
      }
      // The constructor's caller has checked that every slice has mass.
      const double k = 1 / sum;
      for (std::size_t i = 0; i < cells; ++i) {
        d[i] *= k;
        c[i] *= k;
      }
      for (std::size_t j = 0; j < h_; ++j) m[j] *= k;
    }
  }

  std::size_t width() const { return w_; }
  std::size_t height() const { return h_; }
  double at(std::size_t slice, std::size_t i, std::size_t j) const {
    return data_[(slice * h_ + j) * w_ + i];
  }

  // The bilinear interpolant at u (clamped to the square), blended over
  // the nodes of wt, for channel c. A warp's value is its density over the
  // unit square.
  double eval(double ux, double uy, const Weights& wt, std::size_t c = 0) const {
    std::size_t i, j;
    double a, b;
    cell(ux, uy, i, j, a, b);
    double v = 0;
    for (int k = 0; k < wt.n; ++k) {
      const double* d = data_.data() + (wt.node[k] * channels_ + c) * w_ * h_ + j * w_ + i;
      v +=
          wt.w[k] * ((1 - b) * ((1 - a) * d[0] + a * d[1]) + b * ((1 - a) * d[w_] + a * d[w_ + 1]));
    }
    return conditional_.empty() ? v : v * double(w_ - 1) * double(h_ - 1);
  }

  // A warp's inverse: the point of the unit square that its sampling maps
  // to u.
  void invert(double ux, double uy, const Weights& wt, double& sx, double& sy) const {
    std::size_t i, j;
    double a, b;
    cell(ux, uy, i, j, a, b);
    const std::size_t at = j * w_ + i;
    double v00 = 0, v10 = 0, v01 = 0, v11 = 0, c0 = 0, c1 = 0, r0 = 0, r1 = 0, m = 0;
    for (int k = 0; k < wt.n; ++k) {
      const std::size_t s = wt.node[k] * w_ * h_;
      const double w = wt.w[k];
      v00 += w * data_[s + at];
      v10 += w * data_[s + at + 1];
      v01 += w * data_[s + at + w_];
      v11 += w * data_[s + at + w_ + 1];
      c0 += w * conditional_[s + at];
      c1 += w * conditional_[s + at + w_];
      r0 += w * conditional_[s + j * w_ + w_ - 1];
      r1 += w * conditional_[s + (j + 1) * w_ + w_ - 1];
      m += w * marginal_[wt.node[k] * h_ + j];
    }
    // Along x at height b: the density runs linearly from e0 to e1 over
    // the cell; the distribution is the row's, blended between rows j and
    // j + 1, divided by the blended row total.
    const double e0 = (1 - b) * v00 + b * v01, e1 = (1 - b) * v10 + b * v11;
    const double row = (1 - b) * r0 + b * r1;
    const double x = a * (e0 + 0.5 * a * (e1 - e0)) + (1 - b) * c0 + b * c1;
    sx = row > 0 ? x / row : 0;
    sy = m + b * (r0 + 0.5 * b * (r1 - r0));
  }

  // A warp's sampling: the point u whose inverse is s (in the unit square).
  void sample(double sx, double sy, const Weights& wt, double& ux, double& uy) const {
    const auto blend = [&](const std::vector<double>& v, std::size_t stride, std::size_t at) {
      double x = 0;
      for (int k = 0; k < wt.n; ++k) x += wt.w[k] * v[wt.node[k] * stride + at];
      return x;
    };
    const std::size_t cells = w_ * h_;
    sx = std::clamp(sx, 0.0, 1.0);
    sy = std::clamp(sy, 0.0, 1.0);
    // The row: the last whose distribution is below sy.
    std::size_t lo = 0, hi = h_ - 2;
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (blend(marginal_, h_, mid) < sy)
        lo = mid;
      else
        hi = mid - 1;
    }
    const std::size_t j = lo;
    const double r0 = blend(conditional_, cells, j * w_ + w_ - 1);
    const double r1 = blend(conditional_, cells, (j + 1) * w_ + w_ - 1);
    const double b = solve_linear_cdf(r0, r1, sy - blend(marginal_, h_, j));
    // The column, in the row blended at b.
    const double target = sx * ((1 - b) * r0 + b * r1);
    const auto conditional = [&](std::size_t i) {
      return (1 - b) * blend(conditional_, cells, j * w_ + i) +
             b * blend(conditional_, cells, (j + 1) * w_ + i);
    };
    lo = 0;
    hi = w_ - 2;
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (conditional(mid) < target)
        lo = mid;
      else
        hi = mid - 1;
    }
    const std::size_t i = lo;
    const std::size_t at = j * w_ + i;
    const double e0 = (1 - b) * blend(data_, cells, at) + b * blend(data_, cells, at + w_);
    const double e1 = (1 - b) * blend(data_, cells, at + 1) + b * blend(data_, cells, at + w_ + 1);
    const double a = solve_linear_cdf(e0, e1, target - conditional(i));
    ux = (double(i) + a) / double(w_ - 1);
    uy = (double(j) + b) / double(h_ - 1);
  }

 private:
  void cell(double ux, double uy, std::size_t& i, std::size_t& j, double& a, double& b) const {
    const double x = std::clamp(ux, 0.0, 1.0) * double(w_ - 1);
    const double y = std::clamp(uy, 0.0, 1.0) * double(h_ - 1);
    i = std::min(static_cast<std::size_t>(x), w_ - 2);
    j = std::min(static_cast<std::size_t>(y), h_ - 2);
    a = x - double(i);
    b = y - double(j);
  }

  // The t in [0, 1] at which the integral of a density running linearly
  // from f0 to f1 over [0, 1] reaches q: f0 t + (f1 - f0) t^2 / 2 = q, in
  // the form that loses no digits when f0 and f1 are close.
  static double solve_linear_cdf(double f0, double f1, double q) {
    if (!(q > 0)) return 0;
    const double d = f0 * f0 + 2 * q * (f1 - f0);
    const double den = f0 + std::sqrt(std::max(d, 0.0));
    return den > 0 ? std::clamp(2 * q / den, 0.0, 1.0) : 0;
  }

  std::size_t w_ = 0, h_ = 0, channels_ = 1;
  std::vector<double> data_, conditional_, marginal_;
};

// theta of a unit vector, without acos's loss of digits near the normal.
double elevation(const double* d) {
  const double dz = d[2] - 1;
  return 2 * std::asin(std::min(1.0, 0.5 * std::sqrt(d[0] * d[0] + d[1] * d[1] + dz * dz)));
}

double theta_to_u(double theta) { return std::sqrt(std::max(theta, 0.0) * (2 / kPi)); }
double phi_to_u(double phi) { return (phi + kPi) / (2 * kPi); }

}  // namespace

struct RglBsdf::Impl {
  std::string description;
  std::vector<double> theta_i, phi_i, wavelengths;
  bool isotropic = true, jacobian = false;
  int reduction = 1;
  param::OutputKind kind = param::OutputKind::kUnspecified;
  std::size_t channels = 0;
  Table ndf, sigma, vndf, values;
  std::string mask;  // the valid field's bytes, or empty

  Weights weights(double phi, double theta) const {
    std::size_t kp, kt;
    double tp, tt;
    locate(phi_i, phi, kp, tp);
    locate(theta_i, theta, kt, tt);
    Weights w;
    const std::size_t nt = theta_i.size();
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const double wa = a ? tp : 1 - tp, wb = b ? tt : 1 - tt;
        if (wa == 0 || wb == 0) continue;
        w.node[w.n] = (kp + a) * nt + kt + b;
        w.w[w.n++] = wa * wb;
      }
    return w;
  }

  // The factor from the tables' values to the BSDF without cosine.
  double factor(double um_x, double um_y, double uwi_x, double uwi_y, double cos_o) const {
    static const Weights kOne{1, {0, 0, 0, 0}, {1, 0, 0, 0}};
    double k = 1 / cos_o;
    if (jacobian) k *= ndf.eval(um_x, um_y, kOne) / (4 * sigma.eval(uwi_x, uwi_y, kOne));
    return k;
  }
};

namespace {

// The checks of the constructor, each naming the file and the field.
class FieldCheck {
 public:
  explicit FieldCheck(const TensorFile& f) : f_(f) {}

  const TensorField& need(const char* name, std::size_t ndim, TensorType type) const {
    const TensorField* t = f_.find(name);
    if (!t)
      throw DataError(f_.name() + " has no field " + in_quotes(name) +
                      "; an RGL BSDF file holds theta_i, phi_i, ndf, sigma, vndf, jacobian and "
                      "rgb, spectra or luminance");
    if (t->shape.size() != ndim)
      throw bad(*t, "has shape " + t->shape_text() + "; it needs " + std::to_string(ndim) +
                        (ndim == 1 ? " dimension" : " dimensions"));
    if (t->type != type)
      throw bad(*t, "holds " + std::string(name_of(t->type)) + " elements, not " +
                        std::string(name_of(type)) + " ones");
    return *t;
  }

  std::vector<double> finite(const TensorField& t) const {
    std::vector<double> v = f_.values(t, t.type);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        throw bad(t, "element " + std::to_string(i) + " (" + index_text(t, i) + ") is " +
                         format_double(v[i]) + ", not a finite number");
    return v;
  }

  void same(const TensorField& t, std::size_t dim, std::uint64_t n, const std::string& what) const {
    if (t.shape[dim] != n)
      throw bad(t, "has shape " + t.shape_text() + "; its dimension " + std::to_string(dim + 1) +
                       " must be " + std::to_string(n) + ", " + what);
  }

  void grid(const TensorField& t, std::size_t from) const {
    for (std::size_t d = from; d < t.shape.size(); ++d)
      if (t.shape[d] < 2 || t.shape[d] > 65536)
        throw bad(t, "has shape " + t.shape_text() +
                         "; its grid needs 2 to 65536 points along each side");
  }

  DataError bad(const TensorField& t, const std::string& what) const {
    return DataError(f_.name() + ": field " + in_quotes(t.name) + " " + what);
  }

 private:
  static std::string_view name_of(TensorType t) { return name(t); }
  static std::string index_text(const TensorField& t, std::size_t i) {
    std::string s;
    for (std::size_t d = t.shape.size(); d-- > 0;) {
      s = std::to_string(i % t.shape[d]) + (s.empty() ? "" : ", ") + s;
      i /= t.shape[d];
    }
    return "at " + s;
  }
  const TensorFile& f_;
};

void increasing(const FieldCheck& c, const TensorField& t, const std::vector<double>& v, double lo,
                double hi) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] < lo || v[k] > hi)
      throw c.bad(t, "element " + std::to_string(k) + " is " + format_double(v[k]) + ", outside [" +
                         format_double(lo) + ", " + format_double(hi) + "]");
    if (k && !(v[k] > v[k - 1]))
      throw c.bad(t, "element " + std::to_string(k) + " (" + format_double(v[k]) +
                         ") does not follow " + format_double(v[k - 1]) +
                         ": the nodes must increase");
  }
}

}  // namespace

RglBsdf::RglBsdf(const TensorFile& file, RglValues values) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const FieldCheck c(file);
  const TensorField& theta = c.need("theta_i", 1, TensorType::kFloat32);
  const TensorField& phi = c.need("phi_i", 1, TensorType::kFloat32);
  if (theta.shape[0] < 1 || theta.shape[0] > 4096) throw c.bad(theta, "needs 1 to 4096 nodes");
  if (phi.shape[0] < 1 || phi.shape[0] > 4096) throw c.bad(phi, "needs 1 to 4096 nodes");
  m.theta_i = c.finite(theta);
  m.phi_i = c.finite(phi);
  increasing(c, theta, m.theta_i, 0, kPi / 2 + kAngleSlack);
  increasing(c, phi, m.phi_i, -kPi - kAngleSlack, kPi + kAngleSlack);
  const std::size_t np = m.phi_i.size(), nt = m.theta_i.size();
  m.isotropic = np <= 2;
  if (!m.isotropic) {
    // The nodes cover the circle, or half or a quarter of it.
    const double span = m.phi_i.back() - m.phi_i.front();
    const double r = std::rint(2 * kPi / span);
    if (r != 1 && r != 2 && r != 4)
      throw c.bad(phi, "spans " + format_double(span) +
                           " radians; anisotropic nodes cover 2 pi, pi or pi / 2");
    m.reduction = static_cast<int>(r);
  }

  const TensorField& jac = c.need("jacobian", 1, TensorType::kUInt8);
  if (jac.shape[0] != 1) throw c.bad(jac, "has shape " + jac.shape_text() + "; it holds one flag");
  m.jacobian = file.bytes(jac)[0] != 0;
  if (const TensorField* d = file.find("description")) {
    if (d->type != TensorType::kUInt8 || d->shape.size() != 1)
      throw c.bad(*d, "is not text (uint8, one dimension)");
    m.description = std::string(file.bytes(*d));
    while (!m.description.empty() && m.description.back() == '\0') m.description.pop_back();
  }

  const auto plane = [&](const char* name) {
    const TensorField& t = c.need(name, 2, TensorType::kFloat32);
    c.grid(t, 0);
    std::vector<double> v = c.finite(t);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] < 0 || (name == std::string("sigma") && v[i] == 0))
        throw c.bad(t, "element " + std::to_string(i) + " is " + format_double(v[i]) +
                           (v[i] < 0 ? ", a negative density" : "; a projected area is positive"));
    return Table(std::move(v), t.shape[1], t.shape[0], 1, false);
  };
  m.ndf = plane("ndf");
  m.sigma = plane("sigma");

  const TensorField& vndf = c.need("vndf", 4, TensorType::kFloat32);
  c.same(vndf, 0, np, "the count of phi_i");
  c.same(vndf, 1, nt, "the count of theta_i");
  c.grid(vndf, 2);
  {
    std::vector<double> v = c.finite(vndf);
    const std::size_t cells = vndf.shape[2] * vndf.shape[3];
    for (std::size_t s = 0; s < np * nt; ++s) {
      double sum = 0;
      for (std::size_t i = 0; i < cells; ++i) {
        const double x = v[s * cells + i];
        if (x < 0)
          throw c.bad(vndf, "element " + std::to_string(s * cells + i) + " is " + format_double(x) +
                                ", a negative density");
        sum += x;
      }
      if (!(sum > 0))
        throw c.bad(vndf, "is zero everywhere at phi_i " + format_double(m.phi_i[s / nt]) +
                              ", theta_i " + format_double(m.theta_i[s % nt]) +
                              "; a distribution needs some mass");
    }
    m.vndf = Table(std::move(v), vndf.shape[3], vndf.shape[2], 1, true);
  }

  if (values == RglValues::kAuto)
    values = file.find("rgb")         ? RglValues::kRgb
             : file.find("spectra")   ? RglValues::kSpectral
             : file.find("luminance") ? RglValues::kLuminance
                                      : RglValues::kRgb;
  const TensorField* table = nullptr;
  if (values == RglValues::kLuminance) {
    table = &c.need("luminance", 4, TensorType::kFloat32);
    m.kind = param::OutputKind::kLuminance;
    m.channels = 1;
  } else if (values == RglValues::kRgb) {
    table = &c.need("rgb", 5, TensorType::kFloat32);
    c.same(*table, 2, 3, "its three channels");
    m.kind = param::OutputKind::kRgb;
    m.channels = 3;
  } else {
    table = &c.need("spectra", 5, TensorType::kFloat32);
    const TensorField& w = c.need("wavelengths", 1, TensorType::kFloat32);
    if (w.shape[0] < 1 || w.shape[0] > static_cast<std::uint64_t>(stream::kMaxDimOut))
      throw c.bad(w, "needs 1 to " + std::to_string(stream::kMaxDimOut) + " wavelengths");
    m.wavelengths = c.finite(w);
    increasing(c, w, m.wavelengths, 1e-3, 1e6);
    c.same(*table, 2, w.shape[0], "the count of wavelengths");
    m.kind = param::OutputKind::kSpectral;
    m.channels = m.wavelengths.size();
  }
  c.same(*table, 0, np, "the count of phi_i");
  c.same(*table, 1, nt, "the count of theta_i");
  const std::size_t rank = table->shape.size();
  c.grid(*table, rank - 2);
  const std::size_t gh = table->shape[rank - 2], gw = table->shape[rank - 1];
  m.values = Table(c.finite(*table), gw, gh, m.channels, false);

  if (const TensorField* valid = file.find("valid")) {
    const std::uint64_t bits = std::uint64_t{np} * nt * gh * gw;
    if (valid->type != TensorType::kUInt8 || valid->shape.size() != 1 ||
        valid->shape[0] != (bits + 7) / 8)
      throw c.bad(*valid, "is " + std::string(name(valid->type)) + " of shape " +
                              valid->shape_text() + "; the mask of " + std::to_string(bits) +
                              " grid points is " + std::to_string((bits + 7) / 8) + " uint8");
    m.mask = std::string(file.bytes(*valid));
  }
}

RglBsdf::~RglBsdf() = default;
RglBsdf::RglBsdf(RglBsdf&&) noexcept = default;
RglBsdf& RglBsdf::operator=(RglBsdf&&) noexcept = default;

const std::string& RglBsdf::description() const { return impl_->description; }
bool RglBsdf::isotropic() const { return impl_->isotropic; }
int RglBsdf::reduction() const { return impl_->reduction; }
bool RglBsdf::jacobian() const { return impl_->jacobian; }
param::OutputKind RglBsdf::output_kind() const { return impl_->kind; }
int RglBsdf::channels() const { return static_cast<int>(impl_->channels); }
const std::vector<double>& RglBsdf::wavelengths() const { return impl_->wavelengths; }
const std::vector<double>& RglBsdf::theta_i() const { return impl_->theta_i; }
const std::vector<double>& RglBsdf::phi_i() const { return impl_->phi_i; }
int RglBsdf::grid_width() const { return static_cast<int>(impl_->values.width()); }
int RglBsdf::grid_height() const { return static_cast<int>(impl_->values.height()); }
bool RglBsdf::has_valid_mask() const { return !impl_->mask.empty(); }

void RglBsdf::eval(const double wi_in[3], const double wo_in[3], double* out) const {
  const Impl& m = *impl_;
  std::fill(out, out + m.channels, 0.0);
  if (!(wi_in[2] > 0 && wo_in[2] > kHorizonSlack)) return;
  double wi[3] = {wi_in[0], wi_in[1], wi_in[2]}, wo[3] = {wo_in[0], wo_in[1], wo_in[2]};
  if (m.reduction >= 2) {
    // Into the part of the circle the nodes cover: both directions turned
    // or mirrored alike, so that the pair keeps its geometry.
    const bool flip_y = !std::signbit(wi[1]);
    const bool flip_x = !std::signbit(m.reduction == 4 ? wi[0] : wi[1]);
    if (flip_x) wi[0] = -wi[0], wo[0] = -wo[0];
    if (flip_y) wi[1] = -wi[1], wo[1] = -wo[1];
  }
  double h[3] = {wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]};
  const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  for (double& x : h) x /= len;
  const double theta_i = elevation(wi), phi_i = std::atan2(wi[1], wi[0]);
  const double theta_h = elevation(h), phi_h = std::atan2(h[1], h[0]);
  double um_y = phi_to_u(m.isotropic ? phi_h - phi_i : phi_h);
  um_y -= std::floor(um_y);
  const double um_x = theta_to_u(theta_h);
  const Weights w = m.weights(phi_i, theta_i);
  double sx, sy;
  m.vndf.invert(um_x, um_y, w, sx, sy);
  const double k = m.factor(um_x, um_y, theta_to_u(theta_i), phi_to_u(phi_i), wo[2]);
  for (std::size_t c = 0; c < m.channels; ++c) out[c] = m.values.eval(sx, sy, w, c) * k;
}

RglBsdf::Measurement RglBsdf::measurement(int phi_index, int theta_index, int x, int y,
                                          double* out) const {
  const Impl& m = *impl_;
  const double theta_i = m.theta_i.at(static_cast<std::size_t>(theta_index));
  const double phi_i = m.phi_i.at(static_cast<std::size_t>(phi_index));
  Measurement r{};
  r.wi[0] = std::sin(theta_i) * std::cos(phi_i);
  r.wi[1] = std::sin(theta_i) * std::sin(phi_i);
  r.wi[2] = std::cos(theta_i);
  const std::size_t gw = m.values.width(), gh = m.values.height();
  const Weights w = m.weights(phi_i, theta_i);
  double um_x, um_y;
  m.vndf.sample(double(x) / double(gw - 1), double(y) / double(gh - 1), w, um_x, um_y);
  const double theta_h = um_x * um_x * (kPi / 2);
  const double phi_h = (2 * um_y - 1) * kPi + (m.isotropic ? phi_i : 0);
  const double h[3] = {std::sin(theta_h) * std::cos(phi_h), std::sin(theta_h) * std::sin(phi_h),
                       std::cos(theta_h)};
  const double d = 2 * (r.wi[0] * h[0] + r.wi[1] * h[1] + r.wi[2] * h[2]);
  for (int k = 0; k < 3; ++k) r.wo[k] = d * h[k] - r.wi[k];
  const double k = m.factor(um_x, um_y, theta_to_u(theta_i), phi_to_u(phi_i), r.wo[2]);
  const std::size_t node = static_cast<std::size_t>(phi_index) * m.theta_i.size() +
                           static_cast<std::size_t>(theta_index);
  for (std::size_t c = 0; c < m.channels; ++c)
    out[c] = m.values.at(node * m.channels + c, static_cast<std::size_t>(x),
                         static_cast<std::size_t>(y)) *
             k;
  if (!m.mask.empty()) {
    const std::size_t bit =
        (node * gh + static_cast<std::size_t>(y)) * gw + static_cast<std::size_t>(x);
    r.mask_bit = (static_cast<unsigned char>(m.mask[bit / 8]) >> (7 - bit % 8) & 1) != 0;
  }
  return r;
}

stream::Header rgl_header(const RglBsdf& f, const std::string& path) {
  stream::Header h;
  h.output_kind = f.output_kind();
  h.units = param::Units::kPerSteradian;
  h.dim_out = f.channels();
  h.wavelengths = f.wavelengths();
  const std::string stem = file_stem(path);
  h.metadata.push_back({"SAMPLE", "\"" + stem + "\""});
  if (!f.description().empty())
    h.metadata.push_back({"DESCRIPTION", "\"" + f.description() + "\""});
  h.metadata.push_back(
      {"ORIGIN", "\"RGL tensor file " + (path == "-" ? std::string("stdin") : path) + "\""});
  return h;
}

RglReadSummary read_rgl(const std::string& path, stream::SampleSink& sink,
                        const RglReadOptions& options) {
  const TensorFile file = TensorFile::read(path);
  const RglBsdf f(file, options.values);
  RglReadSummary s;
  s.description = f.description();
  s.isotropic = f.isotropic();
  s.reduction = f.reduction();
  s.jacobian = f.jacobian();
  s.output_kind = f.output_kind();
  s.channels = f.channels();
  s.grid_width = f.grid_width();
  s.grid_height = f.grid_height();
  const int np = static_cast<int>(f.phi_i().size()), nt = static_cast<int>(f.theta_i().size());
  s.incident = np * nt;
  s.has_mask = f.has_valid_mask();
  std::vector<double> value(static_cast<std::size_t>(f.channels()));
  const auto each = [&](auto&& visit) {
    for (int a = 0; a < np; ++a)
      for (int b = 0; b < nt; ++b)
        for (int y = 0; y < s.grid_height; ++y)
          for (int x = 0; x < s.grid_width; ++x)
            visit(a, b, x, y, f.measurement(a, b, x, y, value.data()));
  };

  s.mask_reading = s.has_mask ? options.valid : RglValidMask::kIgnore;
  if (s.mask_reading == RglValidMask::kAuto) {
    each([&](int, int, int, int, const RglBsdf::Measurement& r) {
      if (std::abs(r.wo[2]) <= kHorizonSlack) return;
      const bool above = r.wo[2] > 0;
      (*r.mask_bit == above ? s.mask_as_is_votes : s.mask_inverted_votes)++;
    });
    if (s.mask_as_is_votes == s.mask_inverted_votes)
      throw DataError(file.name() +
                      ": cannot tell which way round the valid mask is (its bits agree as often "
                      "with the outgoing directions above the horizon as with those below); say "
                      "how to read it (" +
                      field("valid") + ")");
    s.mask_reading =
        s.mask_as_is_votes > s.mask_inverted_votes ? RglValidMask::kAsIs : RglValidMask::kInverted;
  }

  stream::Header h = rgl_header(f, path);
  h.parametrization = param::Parametrization::kSphericalTlPlTvPv;
  h.dim_in = 4;
  sink.begin(h);
  stream::SampleBlock block(4, f.channels(), false);
  block.reserve(stream::kChunkSamples);
  each([&](int a, int b, int x, int y, const RglBsdf::Measurement& r) {
    if (!(r.wo[2] > kHorizonSlack)) {
      ++s.below_horizon;
      return;
    }
    if (s.mask_reading == RglValidMask::kAsIs || s.mask_reading == RglValidMask::kInverted) {
      const bool valid = *r.mask_bit == (s.mask_reading == RglValidMask::kAsIs);
      if (!valid) {
        ++s.masked;
        return;
      }
    }
    for (double v : value)
      if (!std::isfinite(v))
        throw DataError(file.name() + ": the value at theta_i " +
                        format_double(f.theta_i()[static_cast<std::size_t>(b)]) + ", phi_i " +
                        format_double(f.phi_i()[static_cast<std::size_t>(a)]) +
                        " and its grid point " + std::to_string(x) + ", " + std::to_string(y) +
                        " overflows: the table's value times D(m) / (4 sigma) / cos theta_o is " +
                        format_double(v));
    const double horizontal = std::hypot(r.wo[0], r.wo[1]);
    const double pos[4] = {f.theta_i()[static_cast<std::size_t>(b)],
                           f.phi_i()[static_cast<std::size_t>(a)], std::atan2(horizontal, r.wo[2]),
                           horizontal <= 1e-12 ? 0.0 : std::atan2(r.wo[1], r.wo[0])};
    block.push_back(pos, value.data());
    ++s.samples;
    if (block.size() == stream::kChunkSamples) {
      sink.append(block.view());
      block.clear();
    }
  });
  if (block.size()) sink.append(block.view());
  sink.finish();
  return s;
}

void RglEvaluator::begin(const stream::Header& h) {
  if (!param::is_directional(h.parametrization))
    throw DataError("the RGL BSDF is evaluated at directions; positions in " +
                    std::string(param::name(h.parametrization)) + " are not");
  param_ = h.parametrization;
  evaluated_ = 0;
  stream::Header out = h;
  out.output_kind = f_.output_kind();
  out.units = param::Units::kPerSteradian;
  out.dim_out = f_.channels();
  out.wavelengths = f_.wavelengths();
  out.confidence = stream::Confidence::kNone;
  next_.begin(out);
}

void RglEvaluator::append(const stream::SampleView& v) {
  const auto channels = static_cast<std::size_t>(f_.channels());
  directions_.resize(v.count * param::kCartesianDim);
  values_.resize(v.count * channels);
  param::to_cartesian(param_, v.inputs.data(), v.count, directions_.data());
  for (std::size_t i = 0; i < v.count; ++i) {
    const double* d = directions_.data() + i * param::kCartesianDim;
    // CARTESIAN's order: the view (wo), then the light (wi).
    double* out = values_.data() + i * channels;
    f_.eval(d + 3, d, out);
    for (std::size_t c = 0; c < channels; ++c)
      if (!std::isfinite(out[c]))
        throw DataError("the RGL BSDF overflows at sample " + std::to_string(evaluated_ + i) +
                        " (the table's value times D(m) / (4 sigma) / cos theta_o is " +
                        format_double(out[c]) + ")");
  }
  evaluated_ += v.count;
  next_.append({v.count, v.dim_in, f_.channels(), v.inputs, values_, {}, {}});
}

}  // namespace alta::io
