#include "alta/io/alta_data_writer.h"

#include <unistd.h>

#include <bit>
#include <cstring>

#include "alta/error.h"
#include "alta/io/header_text.h"
#include "alta/io/number_format.h"
#include "alta/stream/sample_check.h"

namespace alta::io {

using stream::Confidence;
using stream::Header;

namespace {

void write_header_lines(FdWriter& out, const Header& h, bool binary, std::uint64_t count) {
  std::string s = "#ALTA_BEGIN_HEADER\n";
  s += "#DIM " + std::to_string(h.dim_in) + " " + std::to_string(h.dim_out) + "\n";
  // ALTA spells SCHLICK_VK "SCHLICK_VH" and knows no other name for it.
  s += "#PARAM_IN " +
       std::string(h.parametrization == param::Parametrization::kSchlickVk
                       ? std::string_view("SCHLICK_VH")
                       : param::name(h.parametrization)) +
       "\n";
  const std::string out_name = param::alta_output_name(h.output_kind, h.units);
  if (!out_name.empty()) s += "#PARAM_OUT " + out_name + "\n";
  // ALTA's names fold units into the kind; say the units when they differ
  // from what the name implies, so that nothing is lost on reading back.
  const auto implied =
      out_name.empty() ? param::OutputDescription{} : *param::parse_alta_output(out_name);
  if (implied.kind != h.output_kind)
    s += "#OUTPUT_KIND " + std::string(param::name(h.output_kind)) + "\n";
  if (implied.units != h.units) s += "#UNITS " + std::string(param::name(h.units)) + "\n";
  if (!h.wavelengths.empty()) {
    s += "#WAVELENGTHS";
    for (double w : h.wavelengths) s += " " + format_double(w);
    s += "\n";
  }
  if (binary) {
    s += "#VS 0\n#VERSION 0\n#FORMAT binary\n";
    s += std::string("#ENDIAN ") + (std::endian::native == std::endian::big ? "big" : "little") +
         "\n#PRECISION ieee754-double\n#SAMPLE_COUNT " + std::to_string(count) + "\n";
  } else {
    s += "#VS " +
         std::to_string(h.confidence == Confidence::kAsymmetric  ? 2
                        : h.confidence == Confidence::kSymmetric ? 1
                                                                 : 0) +
         "\n";
  }
  // Values go out escaped (io/header_text.h) when any needs it, so that a
  // newline in a file name cannot start a line of samples; otherwise as
  // they are, as ALTA writes them.
  bool escape = false;
  for (const auto& m : h.metadata)
    escape = escape || escape_header_key(m.key) != m.key || escape_header_text(m.value) != m.value;
  for (const auto& cmd : h.history) escape = escape || escape_header_text(cmd) != cmd;
  const auto text = [&](const std::string& v) { return escape ? escape_header_text(v) : v; };
  if (escape)
    s += "#" + std::string(kHeaderEscapesKey) + " " + std::string(kHeaderEscapesValue) + "\n";
  for (const auto& m : h.metadata) {
    if (m.key == "#")
      s += m.value.empty() ? "#\n" : "# " + text(m.value) + "\n";
    else
      s += "#" + (escape ? escape_header_key(m.key) : m.key) +
           (m.value.empty() ? "" : " " + text(m.value)) + "\n";
  }
  for (const auto& cmd : h.history) s += "#HISTORY " + text(cmd) + "\n";
  s += "#ALTA_END_HEADER\n";
  out.write(s);
}

}  // namespace

AltaTextWriter::AltaTextWriter(int fd, std::string name) : out_(fd, std::move(name)) {}

void AltaTextWriter::begin(const Header& header) {
  if (++datasets_ > 1)
    throw DataError("the stream holds more than one dataset, and an ALTA text file holds one");
  header_ = header;
  written_ = 0;
  write_header_lines(out_, header, false, 0);
}

void AltaTextWriter::append(const stream::SampleView& v) {
  stream::check_samples(v, written_, "cannot write ALTA text", "ALTA text files");
  written_ += v.count;
  const std::size_t din = static_cast<std::size_t>(v.dim_in);
  const std::size_t dout = static_cast<std::size_t>(v.dim_out);
  const bool symmetric = header_.confidence == Confidence::kSymmetric;
  const std::size_t per_row = din + dout * (v.has_bounds() ? (symmetric ? 2 : 3) : 1);
  for (std::size_t i = 0; i < v.count; ++i) {
    char* buf = out_.reserve(per_row * kMaxFormattedDouble + 1);
    char* p = buf;
    auto put = [&](double x) {
      p = format_shortest(p, x);
      *p++ = ' ';
    };
    for (std::size_t k = 0; k < din; ++k) put(v.inputs[i * din + k]);
    for (std::size_t c = 0; c < dout; ++c) put(v.values[i * dout + c]);
    if (v.has_bounds()) {
      for (std::size_t c = 0; c < dout; ++c) {
        const double lo = v.lower[i * dout + c], up = v.upper[i * dout + c];
        if (symmetric) {
          put(up / 2 - lo / 2);  // (up - lo) / 2 overflows for bounds near +-1.8e308
        } else {
          put(lo);
          put(up);
        }
      }
    }
    p[-1] = '\n';
    out_.commit(static_cast<std::size_t>(p - buf));
  }
}

void AltaTextWriter::finish() { out_.flush(); }

AltaBinaryWriter::AltaBinaryWriter(int fd, std::string name) : out_(fd, std::move(name)) {}

void AltaBinaryWriter::begin(const Header& header) {
  if (++datasets_ > 1)
    throw DataError("the stream holds more than one dataset, and an ALTA binary file holds one");
  if (header.has_bounds())
    throw DataError("ALTA binary data cannot hold confidence intervals; write ALTA text (without " +
                    field("binary") + ") to keep them");
  header_ = header;
  written_ = 0;
  if (header.sample_count) {
    write_header(*header.sample_count);
  } else {
    std::FILE* f = std::tmpfile();
    if (!f)
      throw CannotCreateError(std::string("cannot create a spool file: ") + std::strerror(errno));
    spool_fd_ = ::dup(::fileno(f));
    std::fclose(f);
    spool_ = std::make_unique<FdWriter>(spool_fd_, "spool file");
  }
}

void AltaBinaryWriter::write_header(std::uint64_t count) {
  write_header_lines(out_, header_, true, count);
}

void AltaBinaryWriter::append(const stream::SampleView& v) {
  stream::check_samples(v, written_, "cannot write ALTA binary data", "ALTA binary files");
  if (v.count == 0) return;
  FdWriter& to = spool_ ? *spool_ : out_;
  to.write(last_);
  const std::size_t din = static_cast<std::size_t>(v.dim_in);
  const std::size_t dout = static_cast<std::size_t>(v.dim_out);
  for (std::size_t i = 0; i + 1 < v.count; ++i) {
    to.write(v.inputs.data() + i * din, din * sizeof(double));
    to.write(v.values.data() + i * dout, dout * sizeof(double));
  }
  const std::size_t i = v.count - 1;
  last_.assign(reinterpret_cast<const char*>(v.inputs.data() + i * din), din * sizeof(double));
  last_.append(reinterpret_cast<const char*>(v.values.data() + i * dout), dout * sizeof(double));
  written_ += v.count;
}

void AltaBinaryWriter::finish() {
  if (spool_) {
    spool_->flush();
    write_header(written_);
    if (::lseek(spool_fd_, 0, SEEK_SET) != 0)
      throw IoError(std::string("cannot rewind the spool file: ") + std::strerror(errno));
    std::vector<char> buf(std::size_t{1} << 20);
    for (;;) {
      ssize_t n = ::read(spool_fd_, buf.data(), buf.size());
      if (n < 0) throw IoError(std::string("cannot read the spool file: ") + std::strerror(errno));
      if (n == 0) break;
      out_.write(buf.data(), static_cast<std::size_t>(n));
    }
    spool_.reset();
    ::close(spool_fd_);
    spool_fd_ = -1;
  }
  finished_ = true;
}

void AltaBinaryWriter::write() {
  if (!finished_) throw DataError("no dataset was given to make an ALTA binary file of");
  out_.write(last_);
  last_.clear();
  out_.flush();
}

}  // namespace alta::io
