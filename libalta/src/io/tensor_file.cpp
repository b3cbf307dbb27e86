#include "alta/io/tensor_file.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "alta/error.h"
#include "io/input_file.h"
#include "stream/sniff.h"

namespace alta::io {
namespace {

constexpr char kMagic[12] = {'t', 'e', 'n', 's', 'o', 'r', '_', 'f', 'i', 'l', 'e', '\0'};
// A field needs at least its name length, ndim, type and offset: the count
// of fields is checked against what the file can hold, so that a count of
// four billion is refused before anything is reserved for it.
constexpr std::size_t kMinFieldBytes = 2 + 2 + 1 + 8;
// More dimensions than any array of the format uses, far fewer than a
// hostile ndim of 65535 would make the parser read.
constexpr std::uint16_t kMaxDimensions = 16;

std::string plural(std::uint64_t n, const char* one) {
  return std::to_string(n) + " " + one + (n == 1 ? "" : "s");
}

// Reads the table of fields from the front of a file, refusing to step
// past its end.
class Cursor {
 public:
  Cursor(const std::vector<unsigned char>& b, const std::string& name) : b_(b), name_(name) {}
  std::size_t at() const { return at_; }
  std::size_t left() const { return b_.size() - at_; }
  void need(std::size_t n, const std::string& what) const {
    if (left() < n)
      throw DataError("truncated tensor file? " + name_ + " ends at byte " +
                      std::to_string(b_.size()) + ", inside " + what);
  }
  std::uint64_t uint(std::size_t bytes, const std::string& what) {
    need(bytes, what);
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < bytes; ++k) v |= std::uint64_t{b_[at_ + k]} << (8 * k);
    at_ += bytes;
    return v;
  }
  std::string text(std::size_t n, const std::string& what) {
    need(n, what);
    std::string s(reinterpret_cast<const char*>(b_.data()) + at_, n);
    at_ += n;
    return s;
  }

 private:
  const std::vector<unsigned char>& b_;
  const std::string& name_;
  std::size_t at_ = 0;
};

// A field's name as a message shows it: printable, or in escapes.
std::string shown_name(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return in_quotes(out);
}

}  // namespace

std::string_view name(TensorType t) {
  switch (t) {
    case TensorType::kUInt8:
      return "uint8";
    case TensorType::kInt8:
      return "int8";
    case TensorType::kUInt16:
      return "uint16";
    case TensorType::kInt16:
      return "int16";
    case TensorType::kUInt32:
      return "uint32";
    case TensorType::kInt32:
      return "int32";
    case TensorType::kUInt64:
      return "uint64";
    case TensorType::kInt64:
      return "int64";
    case TensorType::kFloat16:
      return "float16";
    case TensorType::kFloat32:
      return "float32";
    case TensorType::kFloat64:
      return "float64";
    case TensorType::kInvalid:
      break;
  }
  return "invalid";
}

std::size_t element_bytes(TensorType t) {
  switch (t) {
    case TensorType::kUInt8:
    case TensorType::kInt8:
      return 1;
    case TensorType::kUInt16:
    case TensorType::kInt16:
    case TensorType::kFloat16:
      return 2;
    case TensorType::kUInt32:
    case TensorType::kInt32:
    case TensorType::kFloat32:
      return 4;
    case TensorType::kUInt64:
    case TensorType::kInt64:
    case TensorType::kFloat64:
      return 8;
    case TensorType::kInvalid:
      break;
  }
  return 0;
}

std::string TensorField::shape_text() const {
  if (shape.empty()) return "a scalar";
  std::string s;
  for (auto n : shape) s += (s.empty() ? "" : " x ") + std::to_string(n);
  return s;
}

TensorFile TensorFile::read(const std::string& path) {
  InputFile in(path);
  std::vector<unsigned char> bytes;
  if (in.size() >= 0) {
    if (static_cast<unsigned long long>(in.size()) > kMaxTensorFileBytes)
      throw DataError(in.name() + " has " + std::to_string(in.size()) + " bytes, more than the " +
                      std::to_string(kMaxTensorFileBytes) + " alta reads from a tensor file");
    bytes.resize(static_cast<std::size_t>(in.size()));
    // An empty file has no buffer to read into (data() may be null).
    if (!bytes.empty()) bytes.resize(in.read(bytes.data(), bytes.size()));
  } else {
    // A pipe: read in pieces up to the same bound.
    std::size_t got = 0;
    for (;;) {
      if (bytes.size() - got < (std::size_t{1} << 20)) bytes.resize(got + (std::size_t{4} << 20));
      const std::size_t n = in.read(bytes.data() + got, bytes.size() - got);
      got += n;
      if (n == 0) break;
      if (got > kMaxTensorFileBytes)
        throw DataError(in.name() + " holds more than the " + std::to_string(kMaxTensorFileBytes) +
                        " bytes alta reads from a tensor file");
    }
    bytes.resize(got);
  }
  if (bytes.empty()) throw DataError(in.name() + " is empty; did an upstream command fail?");
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    const auto guess = stream::guess_content(std::string_view(
        reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 4096)));
    std::string what = "it does not start with \"tensor_file\"";
    if (guess == stream::ContentGuess::kAltaStream)
      what = "it is an alta stream already";
    else if (guess != stream::ContentGuess::kUnknown && guess != stream::ContentGuess::kEmpty)
      what = stream::describe_guess(guess);
    throw DataError(in.name() + " is not a tensor file (RGL's .bsdf): " + what);
  }
  return parse(in.name(), std::move(bytes));
}

TensorFile TensorFile::parse(std::string name, std::vector<unsigned char> bytes) {
  TensorFile f;
  f.name_ = std::move(name);
  f.bytes_ = std::move(bytes);
  const std::string& n = f.name_;
  if (f.bytes_.size() < sizeof kMagic || std::memcmp(f.bytes_.data(), kMagic, sizeof kMagic) != 0)
    throw DataError(n +
                    " is not a tensor file (RGL's .bsdf): it does not start with "
                    "\"tensor_file\"");
  Cursor c(f.bytes_, n);
  c.text(sizeof kMagic, "the magic");
  f.version_[0] = static_cast<int>(c.uint(1, "the version"));
  f.version_[1] = static_cast<int>(c.uint(1, "the version"));
  if (f.version_[0] != 1)
    throw DataError(n + " is a tensor file of version " + std::to_string(f.version_[0]) + "." +
                    std::to_string(f.version_[1]) + "; alta reads version 1");
  const std::uint64_t count = c.uint(4, "the count of fields");
  if (count > c.left() / kMinFieldBytes)
    throw DataError("truncated tensor file? " + n + " says it holds " + plural(count, "field") +
                    ", more than its " + std::to_string(f.bytes_.size()) + " bytes can describe");
  f.fields_.reserve(count);
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::string which = "field " + std::to_string(k + 1) + " of " + std::to_string(count);
    TensorField t;
    const auto length = static_cast<std::size_t>(c.uint(2, "the name of " + which));
    t.name = c.text(length, "the name of " + which);
    const std::string subject = which + " " + shown_name(t.name);
    const auto ndim = static_cast<std::uint16_t>(c.uint(2, subject));
    const auto type = c.uint(1, subject);
    t.offset = c.uint(8, subject);
    if (ndim > kMaxDimensions)
      throw DataError(n + ": " + subject + " has " + std::to_string(ndim) +
                      " dimensions; a tensor file's arrays have at most " +
                      std::to_string(kMaxDimensions));
    if (type == 0 || type > static_cast<std::uint64_t>(TensorType::kFloat64))
      throw DataError(n + ": " + subject + " has element type " + std::to_string(type) +
                      ", not one of the format's (1 uint8 ... 10 float32, 11 float64)");
    t.type = static_cast<TensorType>(type);
    t.elements = 1;
    bool overflow = false;
    for (std::uint16_t d = 0; d < ndim; ++d) {
      const std::uint64_t s = c.uint(8, subject);
      t.shape.push_back(s);
      if (s != 0 && t.elements > std::numeric_limits<std::uint64_t>::max() / s) overflow = true;
      t.elements *= s;
    }
    const std::uint64_t width = element_bytes(t.type);
    if (overflow || t.elements > std::numeric_limits<std::uint64_t>::max() / width)
      throw DataError(n + ": " + subject + " has shape " + t.shape_text() +
                      ", more elements than any file holds");
    const std::uint64_t bytes = t.elements * width;
    if (t.offset > f.bytes_.size() || bytes > f.bytes_.size() - t.offset)
      throw DataError("truncated tensor file? " + n + ": " + subject + " (" +
                      std::string(io::name(t.type)) + ", " + t.shape_text() + ", " +
                      std::to_string(bytes) + " bytes at offset " + std::to_string(t.offset) +
                      ") ends beyond the file's " + std::to_string(f.bytes_.size()) + " bytes");
    if (f.find(t.name)) throw DataError(n + ": " + subject + " has the name of an earlier field");
    f.fields_.push_back(std::move(t));
  }
  return f;
}

const TensorField* TensorFile::find(std::string_view name) const {
  for (const auto& f : fields_)
    if (f.name == name) return &f;
  return nullptr;
}

const TensorField& TensorFile::field(std::string_view name) const {
  if (const auto* f = find(name)) return *f;
  throw DataError(name_ + " has no field " + in_quotes(std::string(name)));
}

std::vector<double> TensorFile::values(const TensorField& f, TensorType t) const {
  if (f.type != t)
    throw DataError(name_ + ": field " + in_quotes(f.name) + " holds " +
                    std::string(io::name(f.type)) + " elements, not " + std::string(io::name(t)) +
                    " ones");
  std::vector<double> out(static_cast<std::size_t>(f.elements));
  const unsigned char* p = bytes_.data() + f.offset;
  const std::size_t width = element_bytes(t);
  for (std::size_t i = 0; i < out.size(); ++i, p += width) {
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < width; ++k) u |= std::uint64_t{p[k]} << (8 * k);
    switch (t) {
      case TensorType::kFloat32: {
        const auto bits = static_cast<std::uint32_t>(u);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        out[i] = v;
        break;
      }
      case TensorType::kFloat64: {
        double v;
        std::memcpy(&v, &u, sizeof v);
        out[i] = v;
        break;
      }
      case TensorType::kInt8:
        out[i] = static_cast<std::int8_t>(u);
        break;
      case TensorType::kInt16:
        out[i] = static_cast<std::int16_t>(u);
        break;
      case TensorType::kInt32:
        out[i] = static_cast<std::int32_t>(u);
        break;
      case TensorType::kInt64:
        out[i] = static_cast<double>(static_cast<std::int64_t>(u));
        break;
      case TensorType::kFloat16:
        throw DataError(name_ + ": field " + in_quotes(f.name) +
                        " holds float16 elements, which alta does not read");
      default:
        out[i] = static_cast<double>(u);
    }
  }
  return out;
}

std::string_view TensorFile::bytes(const TensorField& f) const {
  return {reinterpret_cast<const char*>(bytes_.data()) + f.offset,
          static_cast<std::size_t>(f.elements * element_bytes(f.type))};
}

}  // namespace alta::io
