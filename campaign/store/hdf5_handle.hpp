#pragma once
/// @file
/// Owning handles for HDF5 identifiers and the few typed reads and writes the store needs.
/// Every failure throws StoreError naming the object.

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jam::campaign {

/// A store that cannot be created, opened or read as expected.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file beside the store (its lock, its write marker) that the system does not let this process
/// write; the message gives the system's reason. Not damage: nothing is set aside.
class StoreUnwritable : public StoreError {
 public:
  using StoreError::StoreError;
};

/// One HDF5 identifier, closed with the function that matches its kind.
class Handle {
 public:
  using Close = herr_t (*)(hid_t);
  Handle() = default;
  /// Takes ownership of id; throws StoreError(what) when id is negative (an HDF5 failure).
  Handle(hid_t id, Close close, const std::string& what);
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t get() const { return id_; }
  /// Gives up ownership: the caller closes the id.
  hid_t release() { return std::exchange(id_, -1); }

 private:
  hid_t id_ = -1;
  Close close_ = nullptr;
};

/// Turns off HDF5's own error printing: the store reports errors as exceptions.
void silence_hdf5_errors();

/// True when path (absolute or relative to location) names an existing link.
bool link_exists(hid_t location, const std::string& path);

/// Opens a group; creates it, with any missing parents, when create is true.
Handle open_group(hid_t location, const std::string& path, bool create);

/// A fixed-length, NUL-terminated string type of n bytes (n >= 1); the store writes no
/// variable-length data, which parallel HDF5 1.10 cannot write.
Handle string_type(std::size_t n);

/// Scalar attributes on an object (written anew if present).
void write_attribute(hid_t object, const std::string& name, const std::string& value);
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
/// A one-dimensional attribute.
void write_attribute(hid_t object, const std::string& name, const std::vector<std::int64_t>& value);
void write_attribute(hid_t object, const std::string& name, const std::vector<std::string>& value);

std::string read_string_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::int64_t read_integer_attribute(hid_t object, const std::string& name);
bool has_attribute(hid_t object, const std::string& name);

/// Texts longer than this [bytes] are written by write_text as datasets: the attributes of one
/// object share its header, which holds at most 64 KiB.
inline constexpr std::size_t text_attribute_limit = 8 * 1024;

/// A text under a group: a string attribute of that name, or a scalar string dataset of that
/// name when it is longer than text_attribute_limit (written anew if present).
void write_text(hid_t group, const std::string& name, const std::string& value);
/// A text written by write_text, whichever form it took.
std::string read_text(hid_t group, const std::string& name);

/// A scalar fixed-length string dataset.
void write_string_dataset(hid_t location, const std::string& path, const std::string& value);
std::string read_string_dataset(hid_t location, const std::string& path);

/// A dataset of rows × cols elements of memory type type (rank 1 when cols is 0), written whole.
Handle write_dataset(hid_t location, const std::string& path, hid_t type, std::uint64_t rows,
                     std::uint64_t cols, const void* data);
/// A rank-1 dataset of n elements of memory type type, written whole, in one chunk with a
/// Fletcher-32 checksum: a flipped bit in it is an error when it is read (StoreError).
Handle write_checked_dataset(hid_t location, const std::string& path, hid_t type, std::uint64_t n,
                             const void* data);
/// The shape of a dataset: {rows, cols}, cols 0 for rank 1, both 0 for a scalar.
std::pair<std::uint64_t, std::uint64_t> dataset_shape(hid_t location, const std::string& path);
/// Reads a whole dataset into data, converting to memory type type.
void read_dataset(hid_t location, const std::string& path, hid_t type, void* data);

}  // namespace jam::campaign
