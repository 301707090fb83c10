#pragma once
/// @file
/// Named, typed, shaped arrays in one self-describing binary file: the format of saved states and
/// job states. A writer and a reader share one visitor interface, v(name, field), so a type
/// states its field list once and both directions follow it.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/field_span.hpp"

namespace jam::core {

/// One stored array: element type, shape (rows × cols, column-major) and raw bytes.
struct FieldArray {
  using Kind = FieldKind;
  Kind kind{};
  std::uint64_t rows = 0, cols = 0;
  std::vector<char> bytes;
};

/// Collects visited fields and writes them atomically (temporary file, fsync, rename).
class FieldFileWriter {
 public:
  /// Visits one field (the types of field_span.hpp).
  template <class T>
  void operator()(const std::string& name, T& x) {
    write_field(*this, name, x);
  }
  /// Keeps a copy of the field's bytes under name; std::logic_error when name is already kept
  /// (two parts of a state visiting one name: the reader would fill both from the first).
  void add(const std::string& name, const FieldSpan& span);
  /// Throws std::runtime_error naming the path on failure.
  void write(const std::string& path) const;

 private:
  std::vector<std::pair<std::string, FieldArray>> fields_;
};

/// Reads a field file and fills visited fields by name; throws std::runtime_error naming the path
/// and the field when the file is not a field file, is truncated, or lacks or mistypes a field.
class FieldFileReader {
 public:
  explicit FieldFileReader(std::string path);
  /// Fills one visited field (the types of field_span.hpp) from the field of that name.
  template <class T>
  void operator()(const std::string& name, T& x) {
    read_field(*this, name, x);
  }
  /// The stored field's count (elements, or columns of triples) once its kind and shape match.
  std::uint64_t extent(const std::string& name, FieldKind kind, FieldShape shape) const;
  /// Copies the stored field into span (sized by extent).
  void fill(const std::string& name, const FieldSpan& span) const;
  const std::string& path() const { return path_; }
  /// True when the file holds a field of this name.
  bool has(const std::string& name) const { return fields_.contains(name); }

 private:
  const FieldArray& take(const std::string& name, FieldKind kind) const;
  std::string path_;
  std::map<std::string, FieldArray> fields_;
};

}  // namespace jam::core
