// Mitsuba's tensor_file container: named, typed, n-dimensional arrays in
// one little-endian file, the form of the RGL/EPFL material database.
//
// A file opens with the 12 bytes "tensor_file\0", a version (two bytes,
// major and minor; 1.0 is the one known), and a uint32 count of fields.
// Each field then says its name (a uint16 length and that many bytes), its
// number of dimensions (uint16), its element type (one byte, TensorType),
// the offset of its data from the start of the file (uint64) and its shape
// (one uint64 per dimension). The data are the elements in row-major order
// (the last index varies fastest), wherever the offsets say.
//
// The parser checks everything a reader could trip over before handing out
// a single element: the magic and version, that the table of fields and
// every field's data lie inside the file, that no shape's element count or
// byte size overflows, that no name occurs twice. The data stay as bytes;
// a field is read with the type its user expects, and a field of another
// type is refused by name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace alta::io {

// The element types, numbered as the files number them (0 is no type).
enum class TensorType : std::uint8_t {
  kInvalid = 0,
  kUInt8,
  kInt8,
  kUInt16,
  kInt16,
  kUInt32,
  kInt32,
  kUInt64,
  kInt64,
  kFloat16,
  kFloat32,
  kFloat64,
};

std::string_view name(TensorType t);  // "uint8", "float32", ...
std::size_t element_bytes(TensorType t);

struct TensorField {
  std::string name;
  TensorType type = TensorType::kInvalid;
  std::uint64_t offset = 0;
  std::vector<std::uint64_t> shape;
  std::uint64_t elements = 0;  // the product of shape (1 for no dimensions)

  std::string shape_text() const;  // "1 x 8 x 32 x 32"
};

// Files larger than this are refused before they are read; the database's
// largest (anisotropic, spectral) files are a few tens of MB.
inline constexpr std::size_t kMaxTensorFileBytes = std::size_t{1} << 30;

class TensorFile {
 public:
  // Reads the file at path ("-" for stdin) whole. Throws NoInputError when
  // it cannot be opened, DataError (naming the file and the field) for
  // anything malformed.
  static TensorFile read(const std::string& path);
  // Parses bytes held in memory; name is what messages call them.
  static TensorFile parse(std::string name, std::vector<unsigned char> bytes);

  const std::string& name() const { return name_; }
  int version_major() const { return version_[0]; }
  int version_minor() const { return version_[1]; }
  const std::vector<TensorField>& fields() const { return fields_; }
  std::size_t size() const { return bytes_.size(); }

  // The field called name, or null.
  const TensorField* find(std::string_view name) const;
  // The field called name; throws DataError when the file has none.
  const TensorField& field(std::string_view name) const;

  // A field's elements, converted to double. Throws DataError when the
  // field is not of type t (naming both types).
  std::vector<double> values(const TensorField& f, TensorType t) const;
  // A uint8 field's bytes as they are.
  std::string_view bytes(const TensorField& f) const;

 private:
  std::string name_;
  std::vector<unsigned char> bytes_;
  int version_[2] = {0, 0};
  std::vector<TensorField> fields_;
};

}  // namespace alta::io
