#include "alta/stream/reader.h"

#include <capnp/any.h>
#include <capnp/compat/json.h>
#include <capnp/pretty-print.h>
#include <capnp/serialize.h>
#include <fcntl.h>
#include <kj/exception.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <optional>
#include <vector>

#include "alta/error.h"
#include "alta/stream/dump.h"
#include "stream/model_frame.h"
#include "stream/sniff.h"
#include "stream/wire.h"

namespace alta::stream {

namespace {

constexpr std::size_t kWord = sizeof(capnp::word);
// Messages larger than this are not plausible for chunks of 65,536 samples
// and are rejected before allocating.
constexpr std::uint64_t kMaxMessageWords = std::uint64_t{1} << 28;  // 2 GiB

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

// Where framed messages come from: a mapped file or a buffered descriptor.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next whole message (segment table included), or an empty array at
  // the end of the input. Valid until the next call. Throws DataError when
  // the input ends inside a message.
  virtual kj::ArrayPtr<const capnp::word> next_message() = 0;
  // Up to n bytes from the start of the input, for guessing its content.
  virtual std::string_view first_bytes(std::size_t n) = 0;

 protected:
  // Size in words of the message whose first bytes are given, or nullopt
  // when more bytes are needed to tell. Throws DataError when the segment
  // table is not plausible.
  std::optional<std::uint64_t> message_words(const unsigned char* p, std::size_t avail,
                                             const std::string& name) {
    if (avail < 8) return std::nullopt;
    const std::uint64_t segments = std::uint64_t{le32(p)} + 1;
    if (segments > 512)
      throw DataError(name + " is not an alta stream: a frame declares " +
                      std::to_string(segments) + " segments");
    const std::uint64_t table_words = (4 + segments * 4 + 7) / 8;
    if (avail < table_words * kWord) return std::nullopt;
    std::uint64_t total = table_words;
    for (std::uint64_t s = 0; s < segments; ++s) total += le32(p + 4 + 4 * s);
    if (total > kMaxMessageWords)
      throw DataError(name + " is not an alta stream: a frame declares " +
                      std::to_string(total * kWord) + " bytes");
    return total;
  }
};

namespace {

class MappedSource : public FrameSource {
 public:
  MappedSource(int fd, std::size_t size, std::string name) : name_(std::move(name)), size_(size) {
    if (size_ > 0) {
      void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
      if (m == MAP_FAILED) throw IoError("cannot map " + in_quotes(name_) + ": " + errno_text());
      base_ = static_cast<const unsigned char*>(m);
      ::madvise(m, size_, MADV_SEQUENTIAL);
    }
  }
  ~MappedSource() override {
    if (base_) ::munmap(const_cast<unsigned char*>(base_), size_);
  }

  kj::ArrayPtr<const capnp::word> next_message() override {
    release_consumed();
    if (offset_ == size_) return nullptr;
    const std::size_t avail = size_ - offset_;
    auto words = message_words(base_ + offset_, avail, name_);
    if (!words || *words * kWord > avail)
      throw DataError("truncated stream: " + name_ + " ends inside a frame; did an upstream command fail?");
    auto msg = kj::ArrayPtr<const capnp::word>(
        reinterpret_cast<const capnp::word*>(base_ + offset_), *words);
    offset_ += *words * kWord;
    return msg;
  }

  std::string_view first_bytes(std::size_t n) override {
    return {reinterpret_cast<const char*>(base_), std::min(n, size_)};
  }

 private:
  // Gives back pages of frames already consumed, so that the resident size
  // stays bounded whatever the size of the file.
  void release_consumed() {
    constexpr std::size_t kStep = std::size_t{2} << 20;
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t upto = offset_ / page * page;
    if (upto >= released_ + kStep || (upto > released_ && offset_ == size_)) {
      // The message handed out last is still in use until this call.
      ::madvise(const_cast<unsigned char*>(base_) + released_, upto - released_, MADV_DONTNEED);
      released_ = upto;
    }
  }

  std::string name_;
  const unsigned char* base_ = nullptr;
  std::size_t size_ = 0;
  std::size_t offset_ = 0;
  std::size_t released_ = 0;
};

class BufferedSource : public FrameSource {
 public:
  BufferedSource(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

  kj::ArrayPtr<const capnp::word> next_message() override {
    // Drop the message handed out last; keep what follows it at word 0 so
    // that every message starts word-aligned.
    if (consumed_ > 0) {
      std::memmove(bytes(), bytes() + consumed_, filled_ - consumed_);
      filled_ -= consumed_;
      consumed_ = 0;
    }
    if (!fill(8)) {
      if (filled_ == 0) return nullptr;
      throw truncated();
    }
    std::optional<std::uint64_t> words;
    while (!(words = message_words(bytes(), filled_, name_)))
      if (!fill(filled_ + 8)) throw truncated();
    if (!fill(*words * kWord)) throw truncated();
    consumed_ = *words * kWord;
    return kj::ArrayPtr<const capnp::word>(buffer_.data(), *words);
  }

  std::string_view first_bytes(std::size_t n) override {
    fill(std::min<std::size_t>(n, 4096));
    return {reinterpret_cast<const char*>(bytes()), std::min(n, filled_)};
  }

 private:
  unsigned char* bytes() { return reinterpret_cast<unsigned char*>(buffer_.data()); }

  DataError truncated() const {
    return DataError("truncated stream: " + name_ +
                     " ends inside a frame; did an upstream command fail?");
  }

  // Reads until at least n bytes are buffered. Returns false at end of input
  // before that.
  bool fill(std::size_t n) {
    if (n > buffer_.size() * kWord) {
      std::size_t words = std::max<std::size_t>((n + kWord - 1) / kWord, 2 * buffer_.size());
      buffer_.resize(std::max<std::size_t>(words, 8192));
    }
    while (filled_ < n) {
      // Read as much as fits: one large read per pipe buffer, not per frame.
      ssize_t got = ::read(fd_, bytes() + filled_, buffer_.size() * kWord - filled_);
      if (got < 0) {
        if (errno == EINTR) continue;
        throw IoError("cannot read " + name_ + ": " + errno_text());
      }
      if (got == 0) return false;
      filled_ += static_cast<std::size_t>(got);
    }
    return true;
  }

  int fd_;
  std::string name_;
  std::vector<capnp::word> buffer_;
  std::size_t filled_ = 0;
  std::size_t consumed_ = 0;
};

}  // namespace

class StreamReader::Impl {
 public:
  explicit Impl(const std::string& path);
  ~Impl();
  bool next_frame();
  bool next_dataset(Header& header);
  bool next_chunk(SampleView& view);

  enum class State { kBetweenDatasets, kInDataset, kFinished };
  std::unique_ptr<FrameSource> source_;
  std::string name_;
  int owned_fd_ = -1;
  State state_ = State::kBetweenDatasets;
  Header current_;
  std::uint64_t samples_read_ = 0;
  std::uint64_t models_skipped_ = 0;
  bool first_frame_ = true;
  std::optional<capnp::FlatArrayMessageReader> message_;
  alta::wire::Frame::Which kind_ = alta::wire::Frame::HEADER;
  std::vector<double> scratch_[4];
  std::function<void(const std::string&)> warning_;
  std::function<void(const ModelFrame&)> model_handler_;
  // Sees every frame as it is read (alta-dump).
  std::function<void(alta::wire::Frame::Reader)> frame_observer_;
};

StreamReader::Impl::Impl(const std::string& path) {
  int fd = 0;
  if (path == "-" || path.empty()) {
    name_ = "stdin";
  } else {
    name_ = path;
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw NoInputError("cannot open " + in_quotes(path) + ": " + errno_text());
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    source_ = std::make_unique<MappedSource>(fd, static_cast<std::size_t>(st.st_size), name_);
    if (fd != 0) ::close(fd);
  } else if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    if (fd != 0) ::close(fd);
    throw NoInputError("cannot read " + in_quotes(path) + ": it is a directory");
  } else {
    source_ = std::make_unique<BufferedSource>(fd, name_);
    owned_fd_ = fd != 0 ? fd : -1;
  }
}

StreamReader::Impl::~Impl() {
  if (owned_fd_ >= 0) ::close(owned_fd_);
}

bool StreamReader::Impl::next_frame() {
  message_.reset();
  if (first_frame_) {
    // Say what the input is before trying to parse it as frames.
    auto guess = guess_content(source_->first_bytes(4096));
    if (guess != ContentGuess::kAltaStream)
      throw DataError(name_ + " is not an alta stream: " + describe_guess(guess));
  }
  for (;;) {
    auto words = source_->next_message();
    if (words.size() == 0) return false;
    capnp::ReaderOptions options;
    options.traversalLimitInWords = words.size() * 2 + 1024;
    try {
      message_.emplace(words, options);
      auto frame = message_->getRoot<alta::wire::Frame>();
      kind_ = frame.which();
      if (frame_observer_) frame_observer_(frame);
      if (first_frame_) {
        // A stream opens with a dataset header, or with a model (a model
        // file is a stream of one model frame).
        const bool header_ok = kind_ == alta::wire::Frame::HEADER &&
                               frame.getHeader().getMagic() == alta::wire::MAGIC;
        if (!header_ok && kind_ != alta::wire::Frame::MODEL)
          throw DataError(name_ + " is not an alta stream: " +
                          (kind_ == alta::wire::Frame::HEADER
                               ? std::string("its first frame has the wrong magic number")
                               : std::string("its first frame is not a dataset header")));
        first_frame_ = false;
      }
      switch (kind_) {
        case alta::wire::Frame::HEADER:
        case alta::wire::Frame::CHUNK:
        case alta::wire::Frame::END:
          return true;
        case alta::wire::Frame::MODEL:
          if (model_handler_) {
            model_handler_(ModelFrame{frame.getModel()});
          } else {
            ++models_skipped_;
          }
          continue;
        default:
          if (warning_) warning_("skipping a frame of a kind this alta does not know (" +
                                 std::to_string(static_cast<int>(kind_)) +
                                 "): the stream comes from a newer alta");
          continue;
      }
    } catch (const kj::Exception& e) {
      throw DataError(name_ + " has a corrupt frame: " + std::string(e.getDescription().cStr()));
    }
  }
}

bool StreamReader::Impl::next_dataset(Header& header) {
  if (state_ == State::kInDataset) {
    throw DataError("internal: next_dataset called before the end of the current dataset");
  }
  if (state_ == State::kFinished) return false;
  if (!next_frame()) {
    state_ = State::kFinished;
    return false;
  }
  try {
    auto frame = message_->getRoot<alta::wire::Frame>();
    if (kind_ != alta::wire::Frame::HEADER)
      throw DataError(name_ + " is corrupt: expected a dataset header, found a " +
                      (kind_ == alta::wire::Frame::CHUNK ? std::string("chunk")
                                                         : std::string("dataset end")));
    if (frame.getHeader().getMagic() != alta::wire::MAGIC)
      throw DataError(name_ + " is corrupt: a dataset header has the wrong magic number");
    current_ = wire_io::from_wire(frame.getHeader());
  } catch (const kj::Exception& e) {
    throw DataError(name_ + " has a corrupt header: " + std::string(e.getDescription().cStr()));
  }
  header = current_;
  samples_read_ = 0;
  state_ = State::kInDataset;
  return true;
}

namespace {

// The doubles of a List(Float64), without copying on little-endian hosts.
std::span<const double> doubles(capnp::List<double>::Reader list, std::vector<double>& scratch) {
  if (list.size() == 0) return {};
  auto raw = capnp::AnyList::Reader(list).getRawBytes();
  if constexpr (std::endian::native == std::endian::little) {
    if (raw.size() == list.size() * sizeof(double) &&
        reinterpret_cast<std::uintptr_t>(raw.begin()) % alignof(double) == 0)
      return {reinterpret_cast<const double*>(raw.begin()), list.size()};
  }
  scratch.resize(list.size());
  for (unsigned i = 0; i < list.size(); ++i) scratch[i] = list[i];
  return scratch;
}

}  // namespace

bool StreamReader::Impl::next_chunk(SampleView& view) {
  if (state_ != State::kInDataset) return false;
  const std::string where = " of " + name_ + " after " + std::to_string(samples_read_) + " samples";
  if (!next_frame())
    throw DataError("truncated stream: " + name_ + " ended inside a dataset after " +
                    std::to_string(samples_read_) + " samples; did an upstream command fail?");
  try {
    auto frame = message_->getRoot<alta::wire::Frame>();
    if (kind_ == alta::wire::Frame::END) {
      const std::uint64_t declared = frame.getEnd().getSampleCount();
      if (declared != samples_read_)
        throw DataError("truncated stream: the dataset" + where + " ends with a count of " +
                        std::to_string(declared));
      if (current_.sample_count && *current_.sample_count != samples_read_)
        throw DataError("truncated stream: the header" + where + " announced " +
                        std::to_string(*current_.sample_count) + " samples");
      state_ = State::kBetweenDatasets;
      return false;
    }
    if (kind_ == alta::wire::Frame::HEADER)
      throw DataError("truncated stream: a new dataset starts in the middle of the dataset" +
                      where + "; did an upstream command fail?");
    auto chunk = frame.getChunk();
    const std::size_t n = chunk.getCount();
    const std::size_t din = static_cast<std::size_t>(current_.dim_in);
    const std::size_t dout = static_cast<std::size_t>(current_.dim_out);
    auto in = chunk.getInputs();
    auto val = chunk.getValues();
    auto lo = chunk.getLower();
    auto up = chunk.getUpper();
    const bool bounds = current_.has_bounds();
    if (in.size() != n * din || val.size() != n * dout ||
        lo.size() != (bounds ? n * dout : 0) || up.size() != (bounds ? n * dout : 0))
      throw DataError("corrupt chunk" + where + ": its arrays do not hold " + std::to_string(n) +
                      " samples of " + std::to_string(din) + " -> " + std::to_string(dout) +
                      (bounds ? " with bounds" : ""));
    view.count = n;
    view.dim_in = current_.dim_in;
    view.dim_out = current_.dim_out;
    view.inputs = doubles(in, scratch_[0]);
    view.values = doubles(val, scratch_[1]);
    view.lower = doubles(lo, scratch_[2]);
    view.upper = doubles(up, scratch_[3]);
    samples_read_ += n;
    return true;
  } catch (const kj::Exception& e) {
    throw DataError("corrupt chunk" + where + ": " + std::string(e.getDescription().cStr()));
  }
}

StreamReader::StreamReader(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}
StreamReader::~StreamReader() = default;
bool StreamReader::next_dataset(Header& header) { return impl_->next_dataset(header); }
bool StreamReader::next_chunk(SampleView& view) { return impl_->next_chunk(view); }
const std::string& StreamReader::name() const { return impl_->name_; }
std::uint64_t StreamReader::samples_read() const { return impl_->samples_read_; }
std::uint64_t StreamReader::models_skipped() const { return impl_->models_skipped_; }
void StreamReader::set_model_handler(std::function<void(const ModelFrame&)> handler) {
  impl_->model_handler_ = std::move(handler);
}
void StreamReader::set_warning_handler(std::function<void(const std::string&)> handler) {
  impl_->warning_ = std::move(handler);
}


void dump_stream(const std::string& path, DumpFormat format,
                 const std::function<void(const std::string&)>& out) {
  StreamReader reader(path);
  capnp::JsonCodec codec;
  reader.impl_->frame_observer_ = [&](alta::wire::Frame::Reader frame) {
    if (format == DumpFormat::kJson) {
      out(std::string(codec.encode(frame).cStr()) + "\n");
    } else {
      out(std::string(kj::str(frame).cStr()) + "\n");
    }
  };
  Header h;
  SampleView v;
  while (reader.next_dataset(h))
    while (reader.next_chunk(v)) {
    }
}

}  // namespace alta::stream
