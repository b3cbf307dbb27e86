#include "alta/io/merl.h"

#include <cmath>
#include <cstring>
#include <numbers>

#include "alta/error.h"
#include "alta/io/fd_writer.h"
#include "alta/param/parametrization.h"
#include "alta/stream/sample_check.h"
#include "io/input_file.h"
#include "stream/sniff.h"

namespace alta::io {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;
constexpr double kDegree = std::numbers::pi / 180;
constexpr std::size_t kRow = std::size_t{kMerlThetaDBins} * kMerlPhiDBins;  // cells per theta_h bin

std::int32_t le_int32(const unsigned char* p) {
  return static_cast<std::int32_t>(std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 |
                                   std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24);
}

// The raw number that MERL's scale maps to value: the inverse of
// raw * scale, exact whenever value came from such a product.
double unscale(double value, double scale) {
  double r = value / scale;
  if (r * scale == value) return r;
  double lo = r, hi = r;
  for (int step = 0; step < 4; ++step) {
    lo = std::nextafter(lo, -INFINITY);
    hi = std::nextafter(hi, INFINITY);
    if (lo * scale == value) return lo;
    if (hi * scale == value) return hi;
  }
  return r;
}

}  // namespace

void merl_bin_position(int i, int j, int k, double c[3]) {
  const double t = static_cast<double>(i) / kMerlThetaHBins;
  c[0] = t * t * kHalfPi;
  c[1] = j * kDegree;
  c[2] = k * kDegree;
}

MerlReadSummary read_merl(const std::string& path, stream::SampleSink& sink,
                          const MerlReadOptions& options) {
  InputFile in(path);
  const std::string_view head = in.peek(12);
  if (head.size() < 12 || stream::guess_content(head) != stream::ContentGuess::kMerlBinary) {
    std::string found = "it does not start with MERL's dimensions 90 90 180";
    if (head.size() >= 12)
      found = "its dimensions are " +
              std::to_string(le_int32(reinterpret_cast<const unsigned char*>(head.data()))) + " " +
              std::to_string(le_int32(reinterpret_cast<const unsigned char*>(head.data()) + 4)) +
              " " +
              std::to_string(le_int32(reinterpret_cast<const unsigned char*>(head.data()) + 8));
    auto guess = stream::guess_content(in.peek(4096));
    if (guess != stream::ContentGuess::kUnknown && guess != stream::ContentGuess::kMerlBinary &&
        guess != stream::ContentGuess::kAltaStream)
      found = stream::describe_guess(guess);
    if (guess == stream::ContentGuess::kEmpty) found = "it is empty";
    throw DataError(in.name() + " is not a MERL binary file: " + found);
  }
  if (in.size() >= 0 && static_cast<std::size_t>(in.size()) != kMerlFileBytes)
    throw DataError(in.name() + " has " + std::to_string(in.size()) +
                    " bytes; a MERL file of 90 x 90 x 180 cells has " +
                    std::to_string(kMerlFileBytes));

  // A regular file is read one theta_h row at a time from each plane; a pipe
  // has to be read whole, since the planes follow one another.
  std::vector<double> whole;
  const bool seekable = in.size() >= 0;
  if (!seekable) {
    char dims[12];
    in.read(dims, 12);
    whole.resize(3 * kMerlCells);
    const std::size_t got = in.read(whole.data(), whole.size() * sizeof(double));
    char extra;
    if (got != whole.size() * sizeof(double) || in.read(&extra, 1) != 0)
      throw DataError(in.name() + " has " +
                      (got != whole.size() * sizeof(double)
                           ? std::to_string(12 + got)
                           : std::string("more than ") + std::to_string(kMerlFileBytes)) +
                      " bytes; a MERL file of 90 x 90 x 180 cells has " +
                      std::to_string(kMerlFileBytes));
  }

  stream::Header h;
  h.parametrization = param::Parametrization::kRusinThTdPd;
  h.dim_in = 3;
  h.output_kind = param::OutputKind::kRgb;
  h.units = param::Units::kPerSteradian;
  h.dim_out = 3;
  const std::string stem = file_stem(path);
  h.metadata.push_back({"SAMPLE", "\"" + stem + "\""});
  h.metadata.push_back(
      {"ORIGIN", "\"MERL BRDF binary " + (path == "-" ? std::string("stdin") : path) + "\""});
  sink.begin(h);

  MerlReadSummary summary;
  std::vector<double> row(3 * kRow);
  stream::SampleBlock block(3, 3, false);
  block.reserve(kRow);
  for (int i = 0; i < kMerlThetaHBins; ++i) {
    const double* planes[3];
    if (seekable) {
      for (int c = 0; c < 3; ++c) {
        const std::size_t offset = 12 + (c * kMerlCells + i * kRow) * sizeof(double);
        in.pread_exact(row.data() + c * kRow, kRow * sizeof(double), offset);
        planes[c] = row.data() + c * kRow;
      }
    } else {
      for (int c = 0; c < 3; ++c) planes[c] = whole.data() + c * kMerlCells + i * kRow;
    }
    block.clear();
    for (int j = 0; j < kMerlThetaDBins; ++j) {
      for (int k = 0; k < kMerlPhiDBins; ++k) {
        const std::size_t cell = static_cast<std::size_t>(j) * kMerlPhiDBins + k;
        const double raw[3] = {planes[0][cell], planes[1][cell], planes[2][cell]};
        ++summary.cells;
        if (!options.keep_negative && (raw[0] < 0 || raw[1] < 0 || raw[2] < 0)) {
          ++summary.dropped_negative;
          continue;
        }
        if (!std::isfinite(raw[0]) || !std::isfinite(raw[1]) || !std::isfinite(raw[2]))
          throw DataError(in.name() + ": cell (" + std::to_string(i) + ", " + std::to_string(j) +
                          ", " + std::to_string(k) + ") holds a number that is not finite");
        double pos[3], val[3];
        merl_bin_position(i, j, k, pos);
        for (int c = 0; c < 3; ++c) val[c] = raw[c] * kMerlScale[c];
        block.push_back(pos, val);
        ++summary.kept;
      }
    }
    if (block.size()) sink.append(block.view());
  }
  sink.finish();
  return summary;
}

MerlWriter::MerlWriter(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
MerlWriter::~MerlWriter() = default;

void MerlWriter::begin(const stream::Header& h) {
  if (++datasets_ > 1)
    throw DataError("the stream holds more than one dataset, and a MERL file holds one");
  if (h.dim_out != 3)
    throw DataError("MERL files hold RGB values, but the data has " + std::to_string(h.dim_out) +
                    " value" + (h.dim_out == 1 ? "" : "s") + " per sample");
  if (h.output_kind != param::OutputKind::kRgb && h.output_kind != param::OutputKind::kUnspecified)
    throw DataError("MERL files hold RGB values, but the data is " +
                    std::string(param::name(h.output_kind)));
  if (h.units == param::Units::kPerSteradianCosine || h.units == param::Units::kEnergy)
    throw DataError("MERL files hold BRDF values (1/sr), but the data is " +
                    std::string(param::name(h.units)));
  if (!param::is_directional(h.parametrization))
    throw DataError("the data's parametrization UNKNOWN_INPUT cannot be placed in MERL's bins");
  header_ = h;
  grid_.assign(3 * kMerlCells, -1.0);
  filled_.assign(kMerlCells, 0);
}

void MerlWriter::append(const stream::SampleView& v) {
  stream::check_samples(v, summary_.samples, "cannot write a MERL file", "MERL files");
  const double* coords = v.inputs.data();
  if (header_.parametrization != param::Parametrization::kRusinThTdPd) {
    scratch_.resize(v.count * param::kCartesianDim);
    coords_.resize(v.count * 3);
    param::to_cartesian(header_.parametrization, v.inputs.data(), v.count, scratch_.data());
    param::from_cartesian(param::Parametrization::kRusinThTdPd, scratch_.data(), v.count,
                          coords_.data());
    coords = coords_.data();
  }
  for (std::size_t s = 0; s < v.count; ++s) {
    const double th = coords[3 * s], td = coords[3 * s + 1];
    double pd = std::fmod(coords[3 * s + 2], 2 * std::numbers::pi);
    if (pd < 0) pd += 2 * std::numbers::pi;
    // MERL stores phi_d over [0, 180) degrees; reciprocity gives the rest.
    if (pd >= std::numbers::pi) pd -= std::numbers::pi;
    constexpr double kSlack = 1e-9;
    if (!(th >= -kSlack && th <= kHalfPi + kSlack && td >= -kSlack && td <= kHalfPi + kSlack))
      throw DataError("sample " + std::to_string(summary_.samples + 1) +
                      " lies outside MERL's domain (theta_h and theta_d in [0, pi/2])");
    const double fi = std::sqrt(std::max(th, 0.0) / kHalfPi) * kMerlThetaHBins;
    const double fj = td / kDegree;
    const double fk = pd / kDegree;
    const long i = std::min<long>(std::lround(fi), kMerlThetaHBins - 1);
    const long j = std::min<long>(std::lround(fj), kMerlThetaDBins - 1);
    const long k = std::lround(fk) % kMerlPhiDBins;
    if (std::abs(fi - std::lround(fi)) > 1e-6 || std::abs(fj - std::lround(fj)) > 1e-6 ||
        std::abs(fk - std::lround(fk)) > 1e-6)
      ++summary_.off_grid;
    const std::size_t cell = static_cast<std::size_t>(i) * kRow +
                             static_cast<std::size_t>(j) * kMerlPhiDBins +
                             static_cast<std::size_t>(k);
    if (filled_[cell])
      ++summary_.duplicates;
    else
      ++summary_.cells_filled;
    filled_[cell] = 1;
    for (int c = 0; c < 3; ++c)
      grid_[c * kMerlCells + cell] = unscale(v.values[3 * s + c], kMerlScale[c]);
    ++summary_.samples;
  }
}

void MerlWriter::finish() { finished_ = true; }

void MerlWriter::write() {
  if (!finished_) throw DataError("no dataset was given to make a MERL file of");
  FdWriter out(fd_, name_);
  const std::int32_t dims[3] = {kMerlThetaHBins, kMerlThetaDBins, kMerlPhiDBins};
  unsigned char le[12];
  for (int d = 0; d < 3; ++d)
    for (int b = 0; b < 4; ++b)
      le[4 * d + b] = static_cast<unsigned char>(static_cast<std::uint32_t>(dims[d]) >> (8 * b));
  out.write(le, sizeof le);
  out.write(grid_.data(), grid_.size() * sizeof(double));
  out.flush();
}

}  // namespace alta::io
