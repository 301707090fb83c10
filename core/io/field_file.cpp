#include "io/field_file.hpp"
#include "io/regular_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace jam::core {

namespace {

constexpr char kMagic[8] = {'J', 'A', 'M', 'S', 'T', 'A', 'T', 'E'};
// Version 2 ends with the FNV-1a hash of every byte before it; version 1 (no hash) still reads.
constexpr std::uint32_t kVersion = 2;
constexpr std::uint32_t kVersionWithoutChecksum = 1;

// 64-bit FNV-1a: a flipped bit or a cut anywhere changes it.
std::uint64_t checksum(const char* bytes, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < n; ++k) {
    h = (h ^ static_cast<unsigned char>(bytes[k])) * 0x100000001b3ull;
  }
  return h;
}
using Kind = FieldArray::Kind;

std::size_t width_of(Kind kind) {
  return kind == Kind::u8 ? 1 : (kind == Kind::i32 ? 4 : 8);
}

// The stored (rows, cols) of a field of this shape and count.
std::pair<std::uint64_t, std::uint64_t> stored_shape(FieldShape shape, std::uint64_t count) {
  return shape == FieldShape::triples ? std::pair{std::uint64_t{3}, count}
                                      : std::pair{count, std::uint64_t{1}};
}

template <class T>
void put(std::ostream& out, const T& x) {
  out.write(reinterpret_cast<const char*>(&x), sizeof(T));
}

template <class T>
T get(std::istream& in, const std::string& path) {
  T x{};
  if (!in.read(reinterpret_cast<char*>(&x), sizeof(T))) {
    throw std::runtime_error(path + ": truncated state file");
  }
  return x;
}

}  // namespace

void FieldFileWriter::add(const std::string& name, const FieldSpan& span) {
  for (const auto& field : fields_) {
    if (field.first == name) {  // a reader keeps the first: the second would be lost unseen
      throw std::logic_error("field file: the field " + name + " is written twice");
    }
  }
  const auto [rows, cols] = stored_shape(span.shape, span.count);
  FieldArray f{span.kind, rows, cols, std::vector<char>(rows * cols * width_of(span.kind))};
  if (!f.bytes.empty()) {
    std::memcpy(f.bytes.data(), span.data, f.bytes.size());
  }
  fields_.emplace_back(name, std::move(f));
}

void FieldFileWriter::write(const std::string& path) const {
  std::ostringstream out;
  out.write(kMagic, sizeof kMagic);
  put(out, kVersion);
  put(out, static_cast<std::uint32_t>(fields_.size()));
  for (const auto& [name, f] : fields_) {
    put(out, static_cast<std::uint16_t>(name.size()));
    out.write(name.data(), static_cast<std::streamsize>(name.size()));
    put(out, f.kind);
    put(out, f.rows);
    put(out, f.cols);
    out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
  }
  std::string bytes = out.str();
  const std::uint64_t sum = checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    throw std::runtime_error(path + ": cannot create " + temporary + ": " + std::strerror(errno));
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (w < 0) {
      ::close(fd);
      throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    throw std::runtime_error(path + ": fsync failed: " + std::strerror(errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(path + ": rename failed: " + std::strerror(errno));
  }
}

FieldFileReader::FieldFileReader(std::string path) : path_(std::move(path)) {
  if (const std::string wrong = not_a_regular_file(path_); !wrong.empty()) {
    throw std::runtime_error(wrong + ": refused as a state file");
  }
  std::string bytes;
  {
    std::ifstream file(path_, std::ios::binary);
    if (!file) {
      throw std::runtime_error(path_ + ": cannot open state file");
    }
    bytes.assign(std::istreambuf_iterator<char>(file), {});
  }
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(path_ + ": not a jamcampaign state file");
  }
  std::uint32_t version = 0;
  if (bytes.size() < sizeof kMagic + sizeof version) {
    throw std::runtime_error(path_ + ": truncated state file");
  }
  std::memcpy(&version, bytes.data() + sizeof kMagic, sizeof version);
  if (version != kVersion && version != kVersionWithoutChecksum) {
    throw std::runtime_error(path_ + ": unsupported state file version");
  }
  if (version == kVersion) {
    std::uint64_t stored = 0;
    if (bytes.size() < sizeof kMagic + sizeof version + sizeof stored) {
      throw std::runtime_error(path_ + ": truncated state file");
    }
    std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
    bytes.resize(bytes.size() - sizeof stored);
    if (checksum(bytes.data(), bytes.size()) != stored) {
      throw std::runtime_error(path_ +
                               ": damaged state file (its checksum does not match: a flipped "
                               "bit, or the file was cut short)");
    }
  }
  const auto file_size = static_cast<std::uint64_t>(bytes.size());
  std::istringstream in(std::move(bytes));
  in.seekg(sizeof kMagic + sizeof version);
  const auto count = get<std::uint32_t>(in, path_);
  for (std::uint32_t k = 0; k < count; ++k) {
    std::string name(get<std::uint16_t>(in, path_), '\0');
    if (!in.read(name.data(), static_cast<std::streamsize>(name.size()))) {
      throw std::runtime_error(path_ + ": truncated state file");
    }
    FieldArray f;
    f.kind = get<Kind>(in, path_);
    f.rows = get<std::uint64_t>(in, path_);
    f.cols = get<std::uint64_t>(in, path_);
    if (f.kind != Kind::f64 && f.kind != Kind::i64 && f.kind != Kind::i32 && f.kind != Kind::u8) {
      throw std::runtime_error(path_ + ": state field " + name + " has an unknown element type");
    }
    const std::size_t width = width_of(f.kind);
    const std::uint64_t remaining = file_size - static_cast<std::uint64_t>(in.tellg());
    const bool empty = f.rows == 0 || f.cols == 0;  // an empty string, at the end of the file too
    if (!empty &&
        (f.rows > remaining || f.cols > remaining || f.cols > remaining / f.rows / width)) {
      throw std::runtime_error(path_ + ": state field " + name +
                               " claims more bytes than the file holds (truncated or corrupt)");
    }
    f.bytes.resize(f.rows * f.cols * width);
    if (!in.read(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()))) {
      throw std::runtime_error(path_ + ": truncated state file (field " + name + ")");
    }
    fields_.emplace(std::move(name), std::move(f));
  }
}

const FieldArray& FieldFileReader::take(const std::string& name, Kind kind) const {
  const auto it = fields_.find(name);
  if (it == fields_.end()) {
    throw std::runtime_error(path_ + ": state field " + name + " is missing");
  }
  if (it->second.kind != kind) {
    throw std::runtime_error(path_ + ": state field " + name + " has the wrong type or shape");
  }
  return it->second;
}

std::uint64_t FieldFileReader::extent(const std::string& name, FieldKind kind,
                                      FieldShape shape) const {
  const FieldArray& f = take(name, kind);
  const std::uint64_t fixed = shape == FieldShape::scalar ? 1 : 3;
  const std::uint64_t count = shape == FieldShape::triples ? f.cols : f.rows;
  const bool free_count = shape == FieldShape::list || shape == FieldShape::triples;
  if ((!free_count && count != fixed) || stored_shape(shape, count) != std::pair{f.rows, f.cols}) {
    throw std::runtime_error(path_ + ": state field " + name + " has the wrong type or shape");
  }
  return count;
}

void FieldFileReader::fill(const std::string& name, const FieldSpan& span) const {
  const FieldArray& f = fields_.at(name);
  if (!f.bytes.empty()) {
    std::memcpy(span.data, f.bytes.data(), f.bytes.size());
  }
}

}  // namespace jam::core
