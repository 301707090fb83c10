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

namespace jam::core {

/// One stored array: element type, shape (rows × cols, column-major) and raw bytes.
struct FieldArray {
  enum class Kind : std::uint8_t { f64 = 1, i64 = 2, i32 = 3, u8 = 4 };
  Kind kind{};
  std::uint64_t rows = 0, cols = 0;
  std::vector<char> bytes;
};

/// Collects visited fields and writes them atomically (temporary file, fsync, rename).
class FieldFileWriter {
 public:
  void operator()(const std::string& name, bool& x);
  void operator()(const std::string& name, double& x);
  void operator()(const std::string& name, std::int64_t& x);
  void operator()(const std::string& name, std::string& x);
  void operator()(const std::string& name, Eigen::Vector3d& x);
  void operator()(const std::string& name, Eigen::VectorXd& x);
  void operator()(const std::string& name, Eigen::Matrix3Xd& x);
  void operator()(const std::string& name, std::vector<double>& x);
  void operator()(const std::string& name, std::vector<std::int64_t>& x);
  void operator()(const std::string& name, std::vector<std::int32_t>& x);
  void operator()(const std::string& name, std::vector<std::uint8_t>& x);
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
  void operator()(const std::string& name, bool& x);
  void operator()(const std::string& name, double& x);
  void operator()(const std::string& name, std::int64_t& x);
  void operator()(const std::string& name, std::string& x);
  void operator()(const std::string& name, Eigen::Vector3d& x);
  void operator()(const std::string& name, Eigen::VectorXd& x);
  void operator()(const std::string& name, Eigen::Matrix3Xd& x);
  void operator()(const std::string& name, std::vector<double>& x);
  void operator()(const std::string& name, std::vector<std::int64_t>& x);
  void operator()(const std::string& name, std::vector<std::int32_t>& x);
  void operator()(const std::string& name, std::vector<std::uint8_t>& x);
  const std::string& path() const { return path_; }
  /// True when the file holds a field of this name.
  bool has(const std::string& name) const { return fields_.contains(name); }

 private:
  const FieldArray& take(const std::string& name, FieldArray::Kind kind) const;
  std::string path_;
  std::map<std::string, FieldArray> fields_;
};

}  // namespace jam::core
