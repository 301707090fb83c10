#pragma once
/// @file
/// A visited field seen as one flat array: its element kind, how its extent is fixed, and its
/// storage. The formats' visitors (the field file here, the HDF5 store in campaign/) write and
/// read every field type through this one description, so the list of field types is here only:
/// bool (stored as a byte, 0 or 1), double, std::int64_t, std::string (bytes), Eigen::Vector3d,
/// Eigen::VectorXd, Eigen::Matrix3Xd, and std::vector of double, std::int64_t, std::int32_t or
/// std::uint8_t.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <type_traits>

namespace jam::core {

/// The element type of a stored array; the numbers are those of the field file format.
enum class FieldKind : std::uint8_t { f64 = 1, i64 = 2, i32 = 3, u8 = 4 };

/// How a field's extent is fixed: one element, three, a list of N, or N columns of three
/// (column-major, the memory order of an [N][3] row-major dataset).
enum class FieldShape : std::uint8_t { scalar, triple, list, triples };

/// A field's storage: count is 1 (scalar), 3 (triple), N (list) or the number of columns N
/// (triples, 3·N elements).
struct FieldSpan {
  FieldKind kind;
  FieldShape shape;
  std::uint64_t count;
  void* data;
};

/// The element kind of an element type.
template <class E>
constexpr FieldKind element_kind() {
  if constexpr (std::is_same_v<E, double>) {
    return FieldKind::f64;
  } else if constexpr (std::is_same_v<E, std::int64_t>) {
    return FieldKind::i64;
  } else if constexpr (std::is_same_v<E, std::int32_t>) {
    return FieldKind::i32;
  } else {
    static_assert(std::is_same_v<E, std::uint8_t> || std::is_same_v<E, char>,
                  "not a field element type");
    return FieldKind::u8;
  }
}

/// How the extent of a field type is fixed.
template <class T>
constexpr FieldShape field_shape() {
  return std::is_arithmetic_v<T>               ? FieldShape::scalar
         : std::is_same_v<T, Eigen::Vector3d>  ? FieldShape::triple
         : std::is_same_v<T, Eigen::Matrix3Xd> ? FieldShape::triples
                                               : FieldShape::list;
}

/// The element kind of a field type.
template <class T>
constexpr FieldKind field_kind() {
  if constexpr (std::is_arithmetic_v<T>) {
    return element_kind<T>();
  } else {
    return element_kind<typename T::value_type>();  // Eigen's Scalar, a container's element
  }
}

/// The storage of x as it is now.
template <class T>
FieldSpan field_span(T& x) {
  constexpr FieldShape shape = field_shape<T>();
  if constexpr (shape == FieldShape::scalar) {
    return {field_kind<T>(), shape, 1, &x};
  } else if constexpr (shape == FieldShape::triples) {
    return {field_kind<T>(), shape, static_cast<std::uint64_t>(x.cols()), x.data()};
  } else {
    return {field_kind<T>(), shape, static_cast<std::uint64_t>(x.size()), x.data()};
  }
}

/// Resizes x to count elements (a list) or count columns (triples); other shapes are fixed.
template <class T>
void resize_field(T& x, std::uint64_t count) {
  constexpr FieldShape shape = field_shape<T>();
  if constexpr (shape == FieldShape::list) {
    x.resize(static_cast<decltype(x.size())>(count));
  } else if constexpr (shape == FieldShape::triples) {
    x.resize(3, static_cast<Eigen::Index>(count));
  }
}

/// Hands x to a format's writer as writer.add(name, span); a bool as a byte.
template <class Writer, class T>
void write_field(Writer& writer, const std::string& name, T& x) {
  if constexpr (std::is_same_v<T, bool>) {
    std::uint8_t byte = x ? 1 : 0;
    writer.add(name, field_span(byte));
  } else {
    writer.add(name, field_span(x));
  }
}

/// Fills x from a format's reader: reader.extent(name, kind, shape) checks the stored field and
/// gives its count, x is resized to it, then reader.fill(name, span) copies it; a bool through a
/// byte.
template <class Reader, class T>
void read_field(Reader& reader, const std::string& name, T& x) {
  if constexpr (std::is_same_v<T, bool>) {
    std::uint8_t byte = 0;
    read_field(reader, name, byte);
    x = byte != 0;
  } else {
    resize_field(x, reader.extent(name, field_kind<T>(), field_shape<T>()));
    reader.fill(name, field_span(x));
  }
}

}  // namespace jam::core
