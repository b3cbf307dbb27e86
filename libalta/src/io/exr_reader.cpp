// read_exr: an OpenEXR image as a 2-D dataset (alta/io/exr.h).
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>
#include <ImfVersion.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include "alta/error.h"
#include "alta/io/exr.h"
#include "alta/io/number_format.h"
#include "io/exr_common.h"
#include "io/input_file.h"
#include "stream/sniff.h"

namespace alta::io {
namespace {

// What OpenEXR would allocate for the pixels a header claims may exceed
// what the file holds by the best ratio of its compressions (deflate's is
// about 1032), beyond a floor that any image of 64 MiB passes.
constexpr std::uint64_t kDecodedFloor = std::uint64_t{64} << 20;
constexpr std::uint64_t kDecodedPerFileByte = 2048;
// The pixels read at a time, whatever the image's size.
constexpr std::size_t kStripBytes = std::size_t{32} << 20;

struct ChannelFact {
  std::string name;
  int type = 0;  // 0 uint, 1 half, 2 float
  int x_sampling = 1, y_sampling = 1;
};

// The header fields that set how much OpenEXR reads and allocates, parsed
// from the bytes before OpenEXR sees them.
struct HeaderFacts {
  bool tiled = false;
  std::int64_t x_min = 0, y_min = 0, x_max = -1, y_max = -1;
  std::vector<ChannelFact> channels;
  int compression = -1;
  std::uint32_t tile_x = 0, tile_y = 0;
  int level_mode = 0;
  std::size_t header_end = 0;
  std::int64_t width() const { return x_max - x_min + 1; }
  std::int64_t height() const { return y_max - y_min + 1; }
};

std::int32_t le32(const unsigned char* p) {
  return static_cast<std::int32_t>(std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 |
                                   std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24);
}

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& name) : b_(bytes), name_(name) {}

  HeaderFacts parse() {
    HeaderFacts f;
    if (b_.size() < 8) truncated("its version field");
    const auto* u = reinterpret_cast<const unsigned char*>(b_.data());
    const int version = le32(u + 4);
    if ((version & 0xff) != 2)
      corrupt("its format version is " + std::to_string(version & 0xff) +
              ", and OpenEXR files have version 2");
    if (version & ~(0xff | Imf::ALL_FLAGS))
      corrupt("its version field holds flags that OpenEXR 2 and 3 do not define");
    if (Imf::isMultiPart(version))
      unsupported("it is a multi-part file, and alta reads single-part images");
    if (Imf::isNonImage(version)) unsupported("it holds deep data, and alta reads flat images");
    f.tiled = Imf::isTiled(version);
    max_name_ = (version & Imf::LONG_NAMES_FLAG) ? 255 : 31;
    pos_ = 8;
    bool window = false, channels = false;
    for (;;) {
      const std::string attr = text("an attribute's name");
      if (attr.empty()) break;
      const std::string type = text("the type of attribute " + attr);
      if (b_.size() - pos_ < 4) truncated("its header");
      const std::int32_t size = le32(bytes(4));
      if (size < 0) corrupt("attribute " + attr + " has a negative size");
      if (static_cast<std::size_t>(size) > b_.size() - pos_) truncated("attribute " + attr);
      const auto* value = bytes(static_cast<std::size_t>(size));
      check_extent(attr, type, value, static_cast<std::size_t>(size));
      if (attr == "dataWindow") {
        if (type != "box2i" || size != 16) corrupt("its dataWindow is not a box2i");
        f.x_min = le32(value);
        f.y_min = le32(value + 4);
        f.x_max = le32(value + 8);
        f.y_max = le32(value + 12);
        window = true;
      } else if (attr == "channels") {
        if (type != "chlist") corrupt("its channels are not a chlist");
        f.channels = channel_list(value, static_cast<std::size_t>(size));
        channels = true;
      } else if (attr == "compression") {
        if (type != "compression" || size != 1) corrupt("its compression is not one byte");
        f.compression = value[0];
      } else if (attr == "tiles" && f.tiled) {
        if (type != "tiledesc" || size != 9) corrupt("its tiles attribute is not a tiledesc");
        f.tile_x = static_cast<std::uint32_t>(le32(value));
        f.tile_y = static_cast<std::uint32_t>(le32(value + 4));
        f.level_mode = value[8] & 0x0f;
      }
    }
    f.header_end = pos_;
    if (!window) corrupt("its header has no dataWindow");
    if (!channels) corrupt("its header has no channel list");
    if (f.compression < 0) corrupt("its header has no compression");
    if (exr::compression_name(f.compression).empty())
      corrupt("its compression " + std::to_string(f.compression) + " is none of OpenEXR's");
    if (f.tiled && f.tile_x == 0) corrupt("it is tiled, and its header says nothing of the tiles");
    return f;
  }

  // OpenEXR reads the values of its own types by what they hold, not by
  // the size their attribute declares: a value that holds more or less
  // than its size would set OpenEXR reading the rest of the header from
  // another place than this parser, where a size could claim anything.
  // The two agree when every value of those types fills its size exactly.
  void check_extent(const std::string& attr, const std::string& type, const unsigned char* value,
                    std::size_t size) const {
    static constexpr std::pair<const char*, std::size_t> kFixed[] = {
        {"box2i", 16},    {"box2f", 16},   {"v2i", 8},      {"v2f", 8},
        {"v2d", 16},      {"v3i", 12},     {"v3f", 12},     {"v3d", 24},
        {"m33f", 36},     {"m33d", 72},    {"m44f", 64},    {"m44d", 128},
        {"int", 4},       {"float", 4},    {"double", 8},   {"compression", 1},
        {"lineOrder", 1}, {"envmap", 1},   {"tiledesc", 9}, {"chromaticities", 32},
        {"keycode", 28},  {"timecode", 8}, {"rational", 8}, {"deepImageState", 1}};
    const auto wrong = [&] {
      corrupt("attribute " + attr + " (" + type + ") does not fill its size of " +
              std::to_string(size) + " bytes");
    };
    for (const auto& [name, bytes] : kFixed)
      if (type == name && size != bytes) wrong();
    if (type == "chlist") {
      // Channels, each a name, its NUL and 16 bytes, then an empty name.
      std::size_t k = 0;
      while (k < size && value[k] != 0) {
        const void* nul = std::memchr(value + k, 0, size - k);
        if (!nul) wrong();
        k = static_cast<std::size_t>(static_cast<const unsigned char*>(nul) - value) + 1 + 16;
      }
      if (k + 1 != size) wrong();
    } else if (type == "stringvector") {
      // Strings, each a 4-byte length and its bytes.
      std::size_t k = 0;
      while (k < size) {
        if (size - k < 4) wrong();
        const std::int32_t n = le32(value + k);
        if (n < 0 || static_cast<std::size_t>(n) > size - k - 4) wrong();
        k += 4 + static_cast<std::size_t>(n);
      }
    } else if (type == "preview") {
      // Its width and height, then 4 bytes a pixel.
      if (size < 8) wrong();
      const auto w = static_cast<std::uint64_t>(static_cast<std::uint32_t>(le32(value)));
      const auto h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(le32(value + 4)));
      if (w > size || h > size || w * h * 4 + 8 != size) wrong();
    } else if (type == "floatvector" && size % 4) {
      wrong();
    }
  }

  [[noreturn]] void corrupt(const std::string& what) const {
    throw DataError(name_ + " is a corrupt OpenEXR image: " + what);
  }
  [[noreturn]] void truncated(const std::string& what) const {
    throw DataError(name_ + " is a truncated OpenEXR image: it ends inside " + what);
  }
  [[noreturn]] void unsupported(const std::string& what) const {
    throw DataError(name_ + " is an OpenEXR file alta does not read: " + what);
  }

 private:
  const unsigned char* bytes(std::size_t n) {
    const auto* p = reinterpret_cast<const unsigned char*>(b_.data()) + pos_;
    pos_ += n;
    return p;
  }
  // A NUL-terminated name of at most max_name_ characters.
  std::string text(const std::string& what) {
    const std::size_t limit = std::min(b_.size(), pos_ + max_name_ + 1);
    const void* nul = std::memchr(b_.data() + pos_, '\0', limit - pos_);
    if (!nul) {
      if (limit == b_.size()) truncated("its header");
      corrupt(what + " is longer than " + std::to_string(max_name_) + " characters");
    }
    const std::size_t n = static_cast<const char*>(nul) - (b_.data() + pos_);
    std::string s(b_.substr(pos_, n));
    pos_ += n + 1;
    return s;
  }
  std::vector<ChannelFact> channel_list(const unsigned char* p, std::size_t size) const {
    std::vector<ChannelFact> list;
    std::size_t k = 0;
    for (;;) {
      if (k >= size) corrupt("its channel list does not end");
      if (p[k] == 0) break;
      const void* nul = std::memchr(p + k, 0, std::min<std::size_t>(size - k, max_name_ + 1));
      if (!nul) corrupt("a channel's name is not terminated within its list");
      const std::size_t n = static_cast<const unsigned char*>(nul) - (p + k);
      ChannelFact c;
      c.name.assign(reinterpret_cast<const char*>(p + k), n);
      k += n + 1;
      if (size - k < 16) corrupt("its channel list ends inside channel " + c.name);
      c.type = le32(p + k);
      c.x_sampling = le32(p + k + 8);
      c.y_sampling = le32(p + k + 12);
      k += 16;
      if (c.type < 0 || c.type > 2)
        corrupt("channel " + c.name + " has pixel type " + std::to_string(c.type) +
                ", none of OpenEXR's");
      if (c.x_sampling < 1 || c.y_sampling < 1)
        corrupt("channel " + c.name + " has a sampling rate below 1");
      list.push_back(std::move(c));
    }
    return list;
  }

  std::string_view b_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t max_name_ = 31;
};

// Refuses a header that claims more than its file can hold, before OpenEXR
// allocates by it.
void check_claims(const HeaderFacts& f, std::size_t file_bytes, const HeaderParser& parser,
                  const std::string& name) {
  const std::int64_t w = f.width(), h = f.height();
  if (w < 1 || h < 1)
    parser.corrupt("its data window (" + std::to_string(f.x_min) + ", " + std::to_string(f.y_min) +
                   ") to (" + std::to_string(f.x_max) + ", " + std::to_string(f.y_max) +
                   ") holds no pixel");
  if (w > kMaxExrSide || h > kMaxExrSide ||
      static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) > kMaxExrPixels)
    throw DataError(name + " is an OpenEXR image of " + std::to_string(w) + " x " +
                    std::to_string(h) + " pixels, more than alta reads (at most " +
                    std::to_string(kMaxExrSide) + " on a side and " +
                    std::to_string(kMaxExrPixels) + " in all)");
  if (f.channels.empty()) parser.corrupt("it has no channel");
  std::uint64_t decoded = 0;
  for (const auto& c : f.channels)
    decoded += (c.type == 1 ? 2u : 4u) *
               static_cast<std::uint64_t>((w + c.x_sampling - 1) / c.x_sampling) *
               static_cast<std::uint64_t>((h + c.y_sampling - 1) / c.y_sampling);
  // Every block has an entry of 8 bytes in the offset table, in the file.
  std::uint64_t blocks;
  if (f.tiled) {
    if (f.tile_x > static_cast<std::uint32_t>(kMaxExrSide) ||
        f.tile_y > static_cast<std::uint32_t>(kMaxExrSide) || f.tile_y == 0)
      parser.corrupt("its tiles of " + std::to_string(f.tile_x) + " x " + std::to_string(f.tile_y) +
                     " pixels are not plausible");
    if (f.level_mode > 2) parser.corrupt("its tiles' level mode is none of OpenEXR's");
    // OpenEXR decodes a tile at a time into a buffer of a whole tile,
    // however small the image.
    std::uint64_t tile_bytes = 0;
    for (const auto& c : f.channels)
      tile_bytes += (c.type == 1 ? 2u : 4u) * std::uint64_t{f.tile_x} * f.tile_y;
    if (tile_bytes > kDecodedFloor + kDecodedPerFileByte * file_bytes)
      throw DataError(
          name + " is a corrupt OpenEXR image: its tiles of " + std::to_string(f.tile_x) + " x " +
          std::to_string(f.tile_y) + " pixels would take " + std::to_string(tile_bytes) +
          " bytes each, far more than its " + std::to_string(file_bytes) + " bytes can hold");
    blocks = static_cast<std::uint64_t>((w + f.tile_x - 1) / f.tile_x) *
             static_cast<std::uint64_t>((h + f.tile_y - 1) / f.tile_y);
  } else {
    blocks = static_cast<std::uint64_t>((h + exr::lines_per_block(f.compression) - 1) /
                                        exr::lines_per_block(f.compression));
  }
  const std::uint64_t after_header = file_bytes - f.header_end;
  if (blocks * 8 > after_header)
    throw DataError(name + " is a truncated OpenEXR image: its header claims " + std::to_string(w) +
                    " x " + std::to_string(h) + " pixels in " + std::to_string(blocks) +
                    " blocks, whose offset table alone is longer than "
                    "the " +
                    std::to_string(after_header) + " bytes after the header");
  if (decoded > kDecodedFloor + kDecodedPerFileByte * file_bytes)
    throw DataError(name + " is a corrupt OpenEXR image: its header claims " + std::to_string(w) +
                    " x " + std::to_string(h) + " pixels of " + std::to_string(f.channels.size()) +
                    " channels, " + std::to_string(decoded) + " bytes, far more than its " +
                    std::to_string(file_bytes) + " bytes can hold");
}

// The file's bytes, bounded: a pipe is read to its end.
std::string read_bytes(InputFile& in) {
  if (in.size() > static_cast<long long>(kMaxExrFileBytes))
    throw DataError(in.name() + " has " + std::to_string(in.size()) +
                    " bytes, more than alta reads as an image (" +
                    std::to_string(kMaxExrFileBytes) + ")");
  std::string bytes;
  if (in.size() >= 0) {
    bytes.resize(static_cast<std::size_t>(in.size()));
    bytes.resize(in.read(bytes.data(), bytes.size()));
    return bytes;
  }
  constexpr std::size_t kStep = std::size_t{1} << 20;
  for (;;) {
    const std::size_t have = bytes.size();
    bytes.resize(have + kStep);
    const std::size_t got = in.read(bytes.data() + have, kStep);
    bytes.resize(have + got);
    if (got < kStep) return bytes;
    if (bytes.size() > kMaxExrFileBytes)
      throw DataError(in.name() + " holds more than " + std::to_string(kMaxExrFileBytes) +
                      " bytes, more than alta reads as an image");
  }
}

void refuse_other_content(const std::string& name, std::string_view head) {
  const auto guess = stream::guess_content(head);
  std::string found;
  switch (guess) {
    case stream::ContentGuess::kEmpty:
      found = "it is empty; did an upstream command fail?";
      break;
    case stream::ContentGuess::kAltaStream:
      found = "it looks like an alta stream, which alta-write-exr makes an image of";
      break;
    case stream::ContentGuess::kUnknown:
      found = "it does not start with OpenEXR's magic number";
      break;
    default:
      found = stream::describe_guess(guess);
  }
  throw DataError(name + " is not an OpenEXR image: " + found);
}

// What one image says of itself: its dataset's header, its layout, the
// channels its values are in, and the positions of its columns and rows.
struct ImageDescription {
  stream::Header header;
  ImageLayout layout;
  std::vector<std::string> channels;
  bool coverage = false;  // channel A: 0 where alta's writer filled a pixel
  std::vector<double> columns, rows;
};

template <class A>
const A* attribute(const Imf::Header& h, const char* name) {
  return h.findTypedAttribute<A>(name);
}

ImageDescription describe_alta_image(const Imf::Header& h, const std::string& name, int W, int H,
                                     const ExrReadOptions& options) {
  const auto bad = [&](const std::string& what) -> DataError {
    return DataError(name + " has corrupt alta attributes: " + what);
  };
  ImageDescription d;
  const int version = attribute<Imf::IntAttribute>(h, exr::kVersion)->value();
  if (version > exr::kImageVersion)
    throw DataError(name + " is an image of a newer alta (its attributes' version is " +
                    std::to_string(version) + "): upgrade alta");
  if (version < 1) throw bad("its version is " + std::to_string(version));
  const auto* p = attribute<Imf::StringAttribute>(h, exr::kParametrization);
  const auto* mn = attribute<Imf::V2dAttribute>(h, exr::kMin);
  const auto* mx = attribute<Imf::V2dAttribute>(h, exr::kMax);
  const auto* kind = attribute<Imf::StringAttribute>(h, exr::kOutputKind);
  const auto* units = attribute<Imf::StringAttribute>(h, exr::kUnits);
  const auto* channels = attribute<Imf::StringVectorAttribute>(h, exr::kChannels);
  const auto* metadata = attribute<Imf::StringVectorAttribute>(h, exr::kMetadata);
  const auto* history = attribute<Imf::StringVectorAttribute>(h, exr::kHistory);
  if (!p || !mn || !mx || !kind || !units || !channels)
    throw bad(
        "one of alta.parametrization, alta.min, alta.max, alta.outputKind, alta.units "
        "and alta.channels is missing or of another type");
  auto& hd = d.header;
  const auto parsed = param::parse_parametrization(p->value());
  if (!parsed || !has_image_layout(*parsed))
    throw bad("alta.parametrization " + in_quotes(p->value()) +
              " is not a parametrization of 2 coordinates");
  if (options.parametrization && *options.parametrization != *parsed)
    throw UsageError(name + " is an image alta wrote in " + std::string(param::name(*parsed)) +
                     ", and " + field("parametrization") +
                     " names the parametrization of other images");
  if (options.min || options.max)
    throw UsageError(name + " is an image alta wrote, which records its ranges: " + field("min") +
                     " and " + field("max") + " apply to other images");
  d.layout = {*parsed, W, H, {mn->value().x, mn->value().y}, {mx->value().x, mx->value().y}};
  if (!std::isfinite(d.layout.min[0]) || !std::isfinite(d.layout.min[1]) ||
      !std::isfinite(d.layout.max[0]) || !std::isfinite(d.layout.max[1]))
    throw bad("its ranges are not finite");
  hd.parametrization = *parsed;
  hd.dim_in = 2;
  const auto k = param::parse_output_kind(kind->value());
  const auto u = param::parse_units(units->value());
  if (!k || !u) throw bad("its output kind or units are none alta knows");
  hd.output_kind = *k;
  hd.units = *u;
  d.channels = channels->value();
  if (d.channels.empty() || d.channels.size() > static_cast<std::size_t>(stream::kMaxDimOut))
    throw bad("alta.channels names " + std::to_string(d.channels.size()) + " channels");
  hd.dim_out = static_cast<int>(d.channels.size());
  for (const auto& c : d.channels) {
    if (!h.channels().findChannel(c))
      throw bad("alta.channels names " + in_quotes(c) + ", which the image does not have");
    if (hd.output_kind == param::OutputKind::kSpectral) {
      const auto s = exr::parse_spectral_channel(c);
      if (!s) throw bad("spectral channel " + in_quotes(c) + " names no wavelength");
      hd.wavelengths.push_back(s->nanometres);
    }
  }
  if (metadata) {
    const auto& m = metadata->value();
    if (m.size() % 2) throw bad("alta.metadata has a key without a value");
    for (std::size_t i = 0; i < m.size(); i += 2) hd.metadata.push_back({m[i], m[i + 1]});
  }
  if (history) hd.history = history->value();
  try {
    hd.validate();
  } catch (const DataError& e) {
    throw bad(e.what());
  }
  d.coverage = attribute<Imf::DoubleAttribute>(h, exr::kFill) != nullptr;
  if (d.coverage && !h.channels().findChannel(exr::kCoverageChannel))
    throw bad("it records a fill value, and has no channel A to say which pixels hold it");
  const auto* cols = attribute<Imf::StringAttribute>(h, exr::kColumns);
  const auto* rows = attribute<Imf::StringAttribute>(h, exr::kRows);
  if (cols || rows) {
    auto c = cols ? exr::parse_numbers(cols->value(), static_cast<std::size_t>(W)) : std::nullopt;
    auto r = rows ? exr::parse_numbers(rows->value(), static_cast<std::size_t>(H)) : std::nullopt;
    if (!c || !r)
      throw bad("alta.x0 and alta.x1 are not " + std::to_string(W) + " and " + std::to_string(H) +
                " finite numbers");
    d.columns = std::move(*c);
    d.rows = std::move(*r);
  }
  return d;
}

ImageDescription describe_foreign_image(const Imf::Header& h, const std::string& name,
                                        const std::string& path, int W, int H,
                                        const ExrReadOptions& options) {
  ImageDescription d;
  auto& hd = d.header;
  const auto p = options.parametrization.value_or(param::Parametrization::kStark2d);
  if (!has_image_layout(p))
    throw UsageError("an image's parametrization has 2 coordinates, and " +
                     std::string(param::name(p)) + " (" + field("parametrization") + ") has " +
                     std::to_string(param::dimension(p)));
  d.layout = default_image_layout(p, W, H);
  if (options.min) d.layout.min = *options.min;
  if (options.max) d.layout.max = *options.max;
  for (int k = 0; k < 2; ++k)
    if (!std::isfinite(d.layout.min[k]) || !std::isfinite(d.layout.max[k]) ||
        !(d.layout.min[k] < d.layout.max[k]))
      throw UsageError("an image's edges must be finite, each " + field("min") + " below its " +
                       field("max") + ": x" + std::to_string(k) + " from " +
                       format_double(d.layout.min[k]) + " to " + format_double(d.layout.max[k]));
  hd.parametrization = p;
  hd.dim_in = 2;
  hd.units = param::Units::kPerSteradian;  // ALTA's plugin says RGB_COLOR: BRDF values

  // Spectral channels first (Fichet et al.'s images also hold an RGB
  // preview of the spectrum), reflective ones before emissive ones.
  std::vector<std::pair<double, std::string>> reflective, emissive;
  std::string all;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    const std::string c = it.name();
    if (all.size() < 200) all += (all.empty() ? "" : ", ") + c;
    if (const auto s = exr::parse_spectral_channel(c))
      (s->emissive ? emissive : reflective).push_back({s->nanometres, c});
  }
  auto& spectral = reflective.empty() ? emissive : reflective;
  if (!spectral.empty()) {
    std::sort(spectral.begin(), spectral.end());
    for (std::size_t k = 1; k < spectral.size(); ++k)
      if (spectral[k].first == spectral[k - 1].first)
        throw DataError(name + " has two channels of the wavelength " +
                        format_double(spectral[k].first) + " nm: " + spectral[k - 1].second +
                        " and " + spectral[k].second);
    if (spectral.size() > static_cast<std::size_t>(stream::kMaxDimOut))
      throw DataError(name + " has " + std::to_string(spectral.size()) +
                      " spectral channels, more than an alta stream holds (" +
                      std::to_string(stream::kMaxDimOut) + ")");
    hd.output_kind = param::OutputKind::kSpectral;
    for (const auto& [w, c] : spectral) {
      hd.wavelengths.push_back(w);
      d.channels.push_back(c);
    }
  } else if (h.channels().findChannel("R") && h.channels().findChannel("G") &&
             h.channels().findChannel("B")) {
    hd.output_kind = param::OutputKind::kRgb;
    d.channels = {"R", "G", "B"};
  } else if (h.channels().findChannel("Y")) {
    hd.output_kind = param::OutputKind::kLuminance;
    d.channels = {"Y"};
  } else {
    throw DataError(name +
                    " has none of the channels alta reads (R, G and B; Y; or spectral "
                    "channels named T.<wavelength>nm): it has " +
                    all);
  }
  hd.dim_out = static_cast<int>(d.channels.size());
  const std::string stem = file_stem(path);
  hd.metadata.push_back({"SAMPLE", "\"" + stem + "\""});
  hd.metadata.push_back(
      {"ORIGIN", "\"OpenEXR image " + (path == "-" ? std::string("stdin") : path) + "\""});
  return d;
}

void limit_openexr_sizes() {
  // OpenEXR's own check of what a header claims, beside ours.
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kMaxExrSide, kMaxExrSide);
    Imf::Header::setMaxTileSize(kMaxExrSide, kMaxExrSide);
  });
}

}  // namespace

ExrReadSummary read_exr(const std::string& path, stream::SampleSink& sink,
                        const ExrReadOptions& options) {
  InputFile in(path);
  const std::string name = in.name();
  const std::string_view head = in.peek(4096);
  if (head.size() < 4 || !Imf::isImfMagic(head.data())) refuse_other_content(name, head);
  const std::string bytes = read_bytes(in);
  HeaderParser parser(bytes, name);
  const HeaderFacts facts = parser.parse();
  check_claims(facts, bytes.size(), parser, name);
  limit_openexr_sizes();

  exr::MemoryIStream stream(bytes.data(), bytes.size(), name);
  std::unique_ptr<Imf::InputFile> file;
  try {
    file = std::make_unique<Imf::InputFile>(stream, 0);
  } catch (const std::exception& e) {
    throw DataError(name + " is a corrupt OpenEXR image: " + exr::describe_failure(e, "header"));
  }
  const Imf::Header& h = file->header();
  const Imath::Box2i dw = h.dataWindow();
  const int W = dw.max.x - dw.min.x + 1, H = dw.max.y - dw.min.y + 1;

  ExrReadSummary summary;
  summary.alta_image = attribute<Imf::IntAttribute>(h, exr::kVersion) != nullptr;
  ImageDescription d = summary.alta_image ? describe_alta_image(h, name, W, H, options)
                                          : describe_foreign_image(h, name, path, W, H, options);
  for (const auto& c : d.channels) {
    const Imf::Channel* ch = h.channels().findChannel(c);
    if (ch->xSampling != 1 || ch->ySampling != 1)
      throw DataError(name + "'s channel " + c + " is subsampled (" +
                      std::to_string(ch->xSampling) + " x " + std::to_string(ch->ySampling) +
                      "), and alta reads one value of each channel per pixel");
    summary.channels += (summary.channels.empty() ? "" : ", ") + c;
  }
  summary.layout = d.layout;
  const ImageLayout& l = d.layout;
  if (d.columns.empty()) {
    d.columns.resize(W);
    d.rows.resize(H);
    for (int i = 0; i < W; ++i) d.columns[i] = pixel_position(l, i, 0)[0];
    for (int j = 0; j < H; ++j) d.rows[j] = pixel_position(l, 0, j)[1];
  }
  const auto keep = [&](int i, int j) {
    return options.keep_invalid ||
           in_parametrization_range(l.parametrization, {d.columns[i], d.rows[j]});
  };
  summary.pixels = static_cast<std::size_t>(W) * H;
  if (!d.coverage) {
    std::uint64_t kept = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) kept += keep(i, j);
    d.header.sample_count = kept;
  }
  sink.begin(d.header);

  // Strips of rows from the bottom of the image (data row 0) up.
  const std::size_t read = d.channels.size() + (d.coverage ? 1 : 0);
  const std::size_t row_bytes = static_cast<std::size_t>(W) * read * sizeof(float);
  const int strip_rows = static_cast<int>(
      std::clamp<std::size_t>(kStripBytes / row_bytes, 1, static_cast<std::size_t>(H)));
  std::vector<float> strip(static_cast<std::size_t>(strip_rows) * W * read);
  const std::size_t dout = d.channels.size();
  stream::SampleBlock block(2, static_cast<int>(dout), false);
  block.reserve(std::min<std::size_t>(stream::kChunkSamples, summary.pixels));
  std::vector<double> value(dout);
  for (int j0 = 0; j0 < H; j0 += strip_rows) {
    const int rows = std::min(strip_rows, H - j0);
    // Data rows j0 .. j0 + rows - 1 are the file's rows y_hi down to y_lo.
    const int y_hi = dw.max.y - j0, y_lo = y_hi - rows + 1;
    Imf::FrameBuffer fb;
    const std::size_t xs = read * sizeof(float);
    for (std::size_t c = 0; c < read; ++c)
      fb.insert(c < dout ? d.channels[c] : std::string(exr::kCoverageChannel),
                Imf::Slice::Make(Imf::FLOAT, strip.data() + c, Imath::V2i(dw.min.x, y_lo), W, rows,
                                 xs, xs * W));
    try {
      file->setFrameBuffer(fb);
      file->readPixels(y_lo, y_hi);
    } catch (const std::exception& e) {
      throw DataError(name +
                      " is a corrupt OpenEXR image: " + exr::describe_failure(e, "pixel data"));
    }
    for (int jj = 0; jj < rows; ++jj) {
      const int j = j0 + jj;
      const float* row = &strip[static_cast<std::size_t>(y_hi - jj - y_lo) * W * read];
      for (int i = 0; i < W; ++i) {
        const float* px = row + static_cast<std::size_t>(i) * read;
        if (d.coverage && px[dout] == 0.0f) {
          ++summary.dropped_filled;
          continue;
        }
        if (!keep(i, j)) {
          ++summary.dropped_invalid;
          continue;
        }
        const double pos[2] = {d.columns[i], d.rows[j]};
        for (std::size_t c = 0; c < dout; ++c) {
          if (!std::isfinite(px[c]))
            throw DataError(name + ": pixel (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") at (" + format_double(pos[0]) + ", " + format_double(pos[1]) +
                            ") holds " + (std::isnan(px[c]) ? "nan" : "inf") + " in channel " +
                            d.channels[c] + "; alta streams hold finite numbers only");
          value[c] = px[c];
        }
        block.push_back(pos, value.data());
        ++summary.kept;
        if (block.size() == stream::kChunkSamples) {
          sink.append(block.view());
          block.clear();
        }
      }
    }
  }
  if (block.size()) sink.append(block.view());
  sink.finish();
  return summary;
}

}  // namespace alta::io
