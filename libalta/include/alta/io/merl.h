// MERL's BRDF binary files (Matusik et al. 2003).
//
// A MERL file holds three int32 dimensions (90, 90, 180), then three planes
// of 1,458,000 doubles, red, green, blue, each indexed by
// phi_d + 180 * theta_d + 16200 * theta_h. Bin (i, j, k) stands for
// theta_h = (i/90)^2 * pi/2, theta_d = j degrees, phi_d = k degrees: the
// lower edges of MERL's bins (ALTA uses their centres; format/SPEC.md says
// more). Values are scaled on reading by 1/1500, 1.15/1500 and 1.66/1500 as
// MERL's own reader does. Negative values mark cells below the horizon or
// not measured: they are dropped unless asked for.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "alta/stream/sink.h"

namespace alta::io {

inline constexpr int kMerlThetaHBins = 90;
inline constexpr int kMerlThetaDBins = 90;
inline constexpr int kMerlPhiDBins = 180;
inline constexpr std::size_t kMerlCells =
    std::size_t{kMerlThetaHBins} * kMerlThetaDBins * kMerlPhiDBins;
inline constexpr std::size_t kMerlFileBytes = 12 + 3 * kMerlCells * sizeof(double);
// Per-channel factors from MERL's raw numbers to reflectance values.
inline constexpr double kMerlScale[3] = {1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0};

// The position of bin (i, j, k) in RUSIN_TH_TD_PD coordinates.
void merl_bin_position(int i, int j, int k, double coords[3]);

struct MerlReadOptions {
  bool keep_negative = false;  // keep MERL's negative (invalid) cells
};

struct MerlReadSummary {
  std::size_t cells = 0;
  std::size_t kept = 0;
  std::size_t dropped_negative = 0;
};

// Reads a MERL file (path "-" for stdin) as one RUSIN_TH_TD_PD -> RGB
// dataset into sink. Throws DataError for a file of the wrong size or
// dimensions, naming what it found.
MerlReadSummary read_merl(const std::string& path, stream::SampleSink& sink,
                          const MerlReadOptions& options = {});

struct MerlWriteSummary {
  std::size_t samples = 0;
  std::size_t cells_filled = 0;
  std::size_t duplicates = 0;  // samples that landed in an already filled cell
  std::size_t off_grid = 0;    // samples not on a bin position (put in the nearest)
};

// Writes one RGB dataset as a MERL file: each sample goes to the bin
// nearest its position (any directional parametrization is converted to
// RUSIN_TH_TD_PD first), cells no sample reaches are written as -1, and
// values are unscaled so that reading the written file gives back exactly
// the values written (the raw numbers within a few ulps: see SPEC.md).
// finish() completes the cells; write() then writes the file on fd. A tool
// calls write() once its input has ended as a stream must (its closing
// frame read), so that an upstream failure after the dataset's end never
// leaves a whole file downstream.
class MerlWriter : public stream::SampleSink {
 public:
  explicit MerlWriter(int fd, std::string name = "stdout");
  ~MerlWriter() override;
  void begin(const stream::Header& header) override;
  void append(const stream::SampleView& samples) override;
  void finish() override;
  // Writes the file finish() completed. Throws DataError when there is none.
  void write();
  const MerlWriteSummary& summary() const { return summary_; }

 private:
  int fd_;
  std::string name_;
  stream::Header header_;
  std::vector<double> grid_;  // 3 planes
  std::vector<std::uint8_t> filled_;
  std::vector<double> scratch_, coords_;
  MerlWriteSummary summary_;
  int datasets_ = 0;
  bool finished_ = false;
};

}  // namespace alta::io
