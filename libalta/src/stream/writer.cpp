#include "alta/stream/writer.h"

#include <capnp/any.h>
#include <capnp/message.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <span>
#include <vector>

#include "alta/error.h"
#include "alta/stream/sample_check.h"
#include "stream/wire.h"

namespace alta::stream {

class StreamWriter::Impl {
 public:
  explicit Impl(int fd) : fd_(fd) {}

  void write(capnp::MessageBuilder& message);

  // Space for one message of up to `words` words, zeroed, reused from chunk
  // to chunk so that writing does not allocate and fault in fresh pages.
  // (The message builder zeroes what it used when it is destroyed.)
  kj::ArrayPtr<capnp::word> first_segment(std::size_t words) {
    if (segment_.size() < words) segment_.assign(words, 0);
    return kj::ArrayPtr<capnp::word>(reinterpret_cast<capnp::word*>(segment_.data()),
                                     segment_.size());
  }

  void write_pending_chunk() {
    if (pending_.size() == 0) return;
    write_chunk(pending_.view());
    pending_.clear();
  }

  void write_chunk(const SampleView& samples) {
    const std::size_t n = samples.count;
    const std::size_t din = static_cast<std::size_t>(header_.dim_in);
    const std::size_t dout = static_cast<std::size_t>(header_.dim_out);
    const bool bounds = header_.has_bounds();
    const std::size_t words = 64 + n * din + n * dout * (bounds ? 3 : 1);
    {
      capnp::MallocMessageBuilder message(first_segment(words));
      auto chunk = message.initRoot<alta::wire::Frame>().initChunk();
      chunk.setCount(static_cast<std::uint32_t>(n));
      fill(chunk.initInputs(static_cast<unsigned>(n * din)), samples.inputs.first(n * din));
      fill(chunk.initValues(static_cast<unsigned>(n * dout)), samples.values.first(n * dout));
      if (bounds) {
        fill(chunk.initLower(static_cast<unsigned>(n * dout)), samples.lower.first(n * dout));
        fill(chunk.initUpper(static_cast<unsigned>(n * dout)), samples.upper.first(n * dout));
      }
      write(message);
    }
  }

  static void fill(capnp::List<double>::Builder list, std::span<const double> from) {
    if (from.empty()) return;
    if constexpr (std::endian::native == std::endian::little) {
      // The list's storage is the message's own memory; the reader view is
      // the documented way to reach its bytes.
      auto raw = capnp::AnyList::Reader(list.asReader()).getRawBytes();
      std::memcpy(const_cast<kj::byte*>(raw.begin()), from.data(), from.size() * sizeof(double));
    } else {
      for (unsigned i = 0; i < from.size(); ++i) list.set(i, from[i]);
    }
  }

  int fd_;
  // capnp::word cannot be copied under clang, so no vector can hold it.
  std::vector<std::uint64_t> segment_;
  Header header_;
  bool in_dataset_ = false;
  SampleBlock pending_;
  std::uint64_t samples_written_ = 0;
  std::uint64_t datasets_written_ = 0;
  bool closed_ = false;
};

void write_close(int fd, std::uint64_t datasets, std::uint64_t models) {
  capnp::MallocMessageBuilder message;
  auto close = message.initRoot<alta::wire::Frame>().initClose();
  close.setDatasets(datasets);
  close.setModels(models);
  wire_io::write_frame(fd, message, "the stream");
}

void StreamWriter::Impl::write(capnp::MessageBuilder& message) {
  if (closed_) throw Error(ExitCode::kInternal, "internal: a frame written after Close");
  wire_io::write_frame(fd_, message, "the stream");
}

StreamWriter::StreamWriter(int fd) {
  if (::isatty(fd))
    throw CannotCreateError(
        "refusing to write a binary alta stream to a terminal; redirect it to a file or pipe "
        "it into another alta tool (e.g. alta-info)");
  impl_ = std::make_unique<Impl>(fd);
}

StreamWriter::~StreamWriter() = default;

void StreamWriter::begin(const Header& header) {
  if (impl_->in_dataset_) throw Error(ExitCode::kInternal, "internal: dataset begun twice");
  header.validate();
  impl_->header_ = header;
  impl_->in_dataset_ = true;
  impl_->samples_written_ = 0;
  impl_->pending_.reset(header.dim_in, header.dim_out, header.has_bounds());
  impl_->pending_.reserve(kChunkSamples);
  capnp::MallocMessageBuilder message;
  wire_io::to_wire(header, message.initRoot<alta::wire::Frame>().initHeader());
  impl_->write(message);
}

void StreamWriter::append(const SampleView& s) {
  auto& p = impl_->pending_;
  if (!impl_->in_dataset_) throw Error(ExitCode::kInternal, "internal: append outside a dataset");
  if (s.dim_in != p.dim_in() || s.dim_out != p.dim_out() || s.has_bounds() != p.has_bounds())
    throw Error(ExitCode::kInternal, "internal: samples do not match the dataset header");
  check_samples(s, impl_->samples_written_, "cannot write the stream", "alta streams");
  const std::size_t din = static_cast<std::size_t>(s.dim_in);
  const std::size_t dout = static_cast<std::size_t>(s.dim_out);
  std::size_t done = 0;
  while (done < s.count) {
    if (p.size() == 0 && s.count - done >= kChunkSamples) {
      // A whole chunk's worth: straight into a frame, without regrouping.
      auto slice = [&](std::span<const double> a, std::size_t dim) {
        return a.empty() ? a : a.subspan(done * dim, kChunkSamples * dim);
      };
      impl_->write_chunk({kChunkSamples, s.dim_in, s.dim_out, slice(s.inputs, din),
                          slice(s.values, dout), slice(s.lower, dout), slice(s.upper, dout)});
      done += kChunkSamples;
      impl_->samples_written_ += kChunkSamples;
      continue;
    }
    const std::size_t take = std::min(s.count - done, kChunkSamples - p.size());
    auto copy = [&](std::span<const double> from, SampleArray& to, std::size_t dim) {
      if (from.empty()) return;
      to.insert(to.end(), from.begin() + done * dim, from.begin() + (done + take) * dim);
    };
    copy(s.inputs, p.inputs(), din);
    copy(s.values, p.values(), dout);
    copy(s.lower, p.lower(), dout);
    copy(s.upper, p.upper(), dout);
    done += take;
    impl_->samples_written_ += take;
    if (p.size() == kChunkSamples) impl_->write_pending_chunk();
  }
}

void StreamWriter::append_sample(const double* in, const double* values, const double* lower,
                                 const double* upper) {
  auto& p = impl_->pending_;
  if (!impl_->in_dataset_) throw Error(ExitCode::kInternal, "internal: append outside a dataset");
  if (p.has_bounds() && (!lower || !upper))
    throw Error(ExitCode::kInternal, "internal: a sample without bounds in a dataset with bounds");
  const auto din = static_cast<std::size_t>(p.dim_in());
  const auto dout = static_cast<std::size_t>(p.dim_out());
  const bool bounds = p.has_bounds();
  const SampleView one{1,
                       p.dim_in(),
                       p.dim_out(),
                       {in, din},
                       {values, dout},
                       bounds ? std::span<const double>(lower, dout) : std::span<const double>(),
                       bounds ? std::span<const double>(upper, dout) : std::span<const double>()};
  check_samples(one, impl_->samples_written_, "cannot write the stream", "alta streams");
  p.push_back(in, values, lower, upper);
  ++impl_->samples_written_;
  if (p.size() == kChunkSamples) impl_->write_pending_chunk();
}

void StreamWriter::finish() {
  if (!impl_->in_dataset_) throw Error(ExitCode::kInternal, "internal: finish outside a dataset");
  impl_->write_pending_chunk();
  if (impl_->header_.sample_count && *impl_->header_.sample_count != impl_->samples_written_)
    throw Error(ExitCode::kInternal,
                "internal: the header announced " + std::to_string(*impl_->header_.sample_count) +
                    " samples but " + std::to_string(impl_->samples_written_) + " were written");
  capnp::MallocMessageBuilder message;
  message.initRoot<alta::wire::Frame>().initEnd().setSampleCount(impl_->samples_written_);
  impl_->write(message);
  impl_->in_dataset_ = false;
  ++impl_->datasets_written_;
}

void StreamWriter::close() {
  if (impl_->in_dataset_) throw Error(ExitCode::kInternal, "internal: close inside a dataset");
  if (impl_->closed_) throw Error(ExitCode::kInternal, "internal: stream closed twice");
  write_close(impl_->fd_, impl_->datasets_written_, 0);
  impl_->closed_ = true;
}

std::uint64_t StreamWriter::samples_written() const { return impl_->samples_written_; }

}  // namespace alta::stream
