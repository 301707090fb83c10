#include "io/field_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <type_traits>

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

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_same_v<T, double>) {
    return Kind::f64;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return Kind::i64;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return Kind::i32;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t> || std::is_same_v<T, char>);
    return Kind::u8;
  }
}

std::size_t width_of(Kind kind) {
  return kind == Kind::u8 ? 1 : (kind == Kind::i32 ? 4 : 8);
}

template <class T>
FieldArray make_field(const T* data, std::uint64_t rows, std::uint64_t cols) {
  FieldArray f{kind_of<T>(), rows, cols, std::vector<char>(rows * cols * sizeof(T))};
  if (!f.bytes.empty()) {
    std::memcpy(f.bytes.data(), data, f.bytes.size());
  }
  return f;
}

template <class T>
void copy_out(const FieldArray& f, T* out) {
  if (!f.bytes.empty()) {
    std::memcpy(out, f.bytes.data(), f.bytes.size());
  }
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

void FieldFileWriter::operator()(const std::string& name, bool& x) {
  const std::uint8_t b = x ? 1 : 0;
  fields_.emplace_back(name, make_field(&b, 1, 1));
}
void FieldFileWriter::operator()(const std::string& name, double& x) {
  fields_.emplace_back(name, make_field(&x, 1, 1));
}
void FieldFileWriter::operator()(const std::string& name, std::int64_t& x) {
  fields_.emplace_back(name, make_field(&x, 1, 1));
}
void FieldFileWriter::operator()(const std::string& name, std::string& x) {
  fields_.emplace_back(name, make_field(x.data(), x.size(), 1));
}
void FieldFileWriter::operator()(const std::string& name, Eigen::Vector3d& x) {
  fields_.emplace_back(name, make_field(x.data(), 3, 1));
}
void FieldFileWriter::operator()(const std::string& name, Eigen::VectorXd& x) {
  fields_.emplace_back(name, make_field(x.data(), static_cast<std::uint64_t>(x.size()), 1));
}
void FieldFileWriter::operator()(const std::string& name, Eigen::Matrix3Xd& x) {
  fields_.emplace_back(name, make_field(x.data(), 3, static_cast<std::uint64_t>(x.cols())));
}
void FieldFileWriter::operator()(const std::string& name, std::vector<double>& x) {
  fields_.emplace_back(name, make_field(x.data(), x.size(), 1));
}
void FieldFileWriter::operator()(const std::string& name, std::vector<std::int64_t>& x) {
  fields_.emplace_back(name, make_field(x.data(), x.size(), 1));
}
void FieldFileWriter::operator()(const std::string& name, std::vector<std::int32_t>& x) {
  fields_.emplace_back(name, make_field(x.data(), x.size(), 1));
}
void FieldFileWriter::operator()(const std::string& name, std::vector<std::uint8_t>& x) {
  fields_.emplace_back(name, make_field(x.data(), x.size(), 1));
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

namespace {
void require_shape(const FieldArray& f, std::uint64_t rows, std::uint64_t cols,
                   const std::string& path, const std::string& name) {
  if (f.rows != rows || f.cols != cols) {
    throw std::runtime_error(path + ": state field " + name + " has the wrong type or shape");
  }
}
}  // namespace

void FieldFileReader::operator()(const std::string& name, bool& x) {
  const FieldArray& f = take(name, Kind::u8);
  require_shape(f, 1, 1, path_, name);
  std::uint8_t b = 0;
  copy_out(f, &b);
  x = b != 0;
}
void FieldFileReader::operator()(const std::string& name, double& x) {
  const FieldArray& f = take(name, Kind::f64);
  require_shape(f, 1, 1, path_, name);
  copy_out(f, &x);
}
void FieldFileReader::operator()(const std::string& name, std::int64_t& x) {
  const FieldArray& f = take(name, Kind::i64);
  require_shape(f, 1, 1, path_, name);
  copy_out(f, &x);
}
void FieldFileReader::operator()(const std::string& name, std::string& x) {
  const FieldArray& f = take(name, Kind::u8);
  require_shape(f, f.rows, 1, path_, name);
  x.assign(f.bytes.begin(), f.bytes.end());
}
void FieldFileReader::operator()(const std::string& name, Eigen::Vector3d& x) {
  const FieldArray& f = take(name, Kind::f64);
  require_shape(f, 3, 1, path_, name);
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, Eigen::VectorXd& x) {
  const FieldArray& f = take(name, Kind::f64);
  require_shape(f, f.rows, 1, path_, name);
  x.resize(static_cast<Eigen::Index>(f.rows));
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, Eigen::Matrix3Xd& x) {
  const FieldArray& f = take(name, Kind::f64);
  require_shape(f, 3, f.cols, path_, name);
  x.resize(3, static_cast<Eigen::Index>(f.cols));
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, std::vector<double>& x) {
  const FieldArray& f = take(name, Kind::f64);
  require_shape(f, f.rows, 1, path_, name);
  x.resize(f.rows);
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, std::vector<std::int64_t>& x) {
  const FieldArray& f = take(name, Kind::i64);
  require_shape(f, f.rows, 1, path_, name);
  x.resize(f.rows);
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, std::vector<std::int32_t>& x) {
  const FieldArray& f = take(name, Kind::i32);
  require_shape(f, f.rows, 1, path_, name);
  x.resize(f.rows);
  copy_out(f, x.data());
}
void FieldFileReader::operator()(const std::string& name, std::vector<std::uint8_t>& x) {
  const FieldArray& f = take(name, Kind::u8);
  require_shape(f, f.rows, 1, path_, name);
  x.resize(f.rows);
  copy_out(f, x.data());
}

}  // namespace jam::core
