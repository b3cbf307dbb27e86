#include "alta/stats/dataset_summary.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "alta/error.h"
#include "alta/io/header_text.h"
#include "alta/io/number_format.h"

namespace alta::stats {

void Summarizer::begin(const stream::Header& header) {
  DatasetSummary s;
  s.header = header;
  const auto din = static_cast<std::size_t>(header.dim_in);
  const auto dout = static_cast<std::size_t>(header.dim_out);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  s.input_min.assign(din, kInf);
  s.input_max.assign(din, -kInf);
  s.value_min.assign(dout, kInf);
  s.value_max.assign(dout, -kInf);
  s.value_sum.assign(dout, 0.0);
  summaries_.push_back(std::move(s));
}

void Summarizer::append(const stream::SampleView& v) {
  if (summaries_.empty()) throw Error(ExitCode::kInternal, "internal: append before begin");
  auto& s = summaries_.back();
  const auto din = static_cast<std::size_t>(v.dim_in), dout = static_cast<std::size_t>(v.dim_out);
  for (std::size_t i = 0; i < v.count; ++i) {
    const double* x = v.input(i);
    for (std::size_t k = 0; k < din; ++k) {
      s.input_min[k] = std::min(s.input_min[k], x[k]);
      s.input_max[k] = std::max(s.input_max[k], x[k]);
    }
    const double* y = v.value(i);
    bool negative = false;
    for (std::size_t c = 0; c < dout; ++c) {
      s.value_min[c] = std::min(s.value_min[c], y[c]);
      s.value_max[c] = std::max(s.value_max[c], y[c]);
      s.value_sum[c] += y[c];
      negative |= y[c] < 0;
    }
    s.negative_values += negative;
  }
  s.count += v.count;
}

namespace {

std::string range_line(const std::string& label, double lo, double hi,
                       const std::string& extra = "") {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-10s %24s %24s%s\n", label.c_str(),
                io::format_double(lo).c_str(), io::format_double(hi).c_str(), extra.c_str());
  return buf;
}

std::string confidence_name(stream::Confidence c) {
  switch (c) {
    case stream::Confidence::kNone:
      return "none";
    case stream::Confidence::kSymmetric:
      return "symmetric intervals";
    case stream::Confidence::kAsymmetric:
      return "lower and upper bounds";
  }
  return "none";
}

}  // namespace

std::string format_summary(const DatasetSummary& s) {
  const auto& h = s.header;
  std::string out;
  out += "parametrization: " + std::string(param::name(h.parametrization)) + "\n";
  out += "dimensions:      " + std::to_string(h.dim_in) + " -> " + std::to_string(h.dim_out) + "\n";
  out += "values:          " + std::string(param::name(h.output_kind)) + ", " +
         std::string(param::name(h.units)) + "\n";
  if (!h.wavelengths.empty()) {
    out += "wavelengths:    ";
    for (double w : h.wavelengths) out += " " + io::format_double(w);
    out += "\n";
  }
  out += "confidence:      " + confidence_name(h.confidence) + "\n";
  out += "samples:         " + std::to_string(s.count) + "\n";
  if (s.negative_values)
    out += "negative:        " + std::to_string(s.negative_values) + " samples\n";
  if (s.count) {
    char head[256];
    std::snprintf(head, sizeof head, "  %-10s %24s %24s\n", "input", "min", "max");
    out += head;
    for (std::size_t k = 0; k < s.input_min.size(); ++k)
      out += range_line("x" + std::to_string(k), s.input_min[k], s.input_max[k]);
    std::snprintf(head, sizeof head, "  %-10s %24s %24s %24s\n", "value", "min", "max", "mean");
    out += head;
    for (std::size_t c = 0; c < s.value_min.size(); ++c) {
      char mean[64];
      std::snprintf(mean, sizeof mean, " %24s",
                    io::format_double(s.value_sum[c] / static_cast<double>(s.count)).c_str());
      out += range_line("y" + std::to_string(c), s.value_min[c], s.value_max[c], mean);
    }
  }
  // Escaped as ALTA text headers are: a control byte of an input (a
  // newline in a file name, a terminal's escape sequence) is shown, not
  // sent to the terminal.
  for (const auto& m : h.metadata)
    out += "metadata:        " + io::escape_header_text(m.key, true) + " " +
           io::escape_header_text(m.value, true) + "\n";
  for (std::size_t i = 0; i < h.history.size(); ++i)
    out += "history " + std::to_string(i + 1) + ":       " +
           io::escape_header_text(h.history[i], true) + "\n";
  return out;
}

}  // namespace alta::stats
