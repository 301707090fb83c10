#include "io/state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace jam::core {

namespace {

constexpr char kMagic[8] = {'J', 'A', 'M', 'S', 'T', 'A', 'T', 'E'};
constexpr std::uint32_t kVersion = 1;

enum class Kind : std::uint8_t { f64 = 1, i64 = 2, i32 = 3, u8 = 4 };

struct Field {
  Kind kind{};
  std::uint64_t rows = 0, cols = 0;
  std::vector<char> bytes;
};

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_same_v<T, double>) {
    return Kind::f64;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return Kind::i64;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return Kind::i32;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>);
    return Kind::u8;
  }
}

template <class T>
Field make_field(const T* data, std::uint64_t rows, std::uint64_t cols) {
  Field f{kind_of<T>(), rows, cols, std::vector<char>(rows * cols * sizeof(T))};
  if (!f.bytes.empty()) {
    std::memcpy(f.bytes.data(), data, f.bytes.size());
  }
  return f;
}

// Turns each visited field into a shaped array.
struct Collector {
  std::vector<std::pair<std::string, Field>> fields;
  void operator()(const char* name, bool& x) {
    const std::uint8_t b = x ? 1 : 0;
    fields.emplace_back(name, make_field(&b, 1, 1));
  }
  void operator()(const char* name, double& x) { fields.emplace_back(name, make_field(&x, 1, 1)); }
  void operator()(const char* name, std::int64_t& x) {
    fields.emplace_back(name, make_field(&x, 1, 1));
  }
  void operator()(const char* name, Eigen::Vector3d& x) {
    fields.emplace_back(name, make_field(x.data(), 3, 1));
  }
  void operator()(const char* name, Eigen::VectorXd& x) {
    fields.emplace_back(name, make_field(x.data(), static_cast<std::uint64_t>(x.size()), 1));
  }
  void operator()(const char* name, Eigen::Matrix3Xd& x) {
    fields.emplace_back(name, make_field(x.data(), 3, static_cast<std::uint64_t>(x.cols())));
  }
  template <class T>
  void operator()(const char* name, std::vector<T>& x) {
    fields.emplace_back(name, make_field(x.data(), x.size(), 1));
  }
};

// Fills each visited field from the arrays read from a file.
struct Filler {
  const std::string& path;
  std::map<std::string, Field>& fields;

  template <class T>
  const Field& take(const char* name, std::uint64_t rows, std::uint64_t cols, bool any_cols) {
    const auto it = fields.find(name);
    if (it == fields.end()) {
      throw std::runtime_error(path + ": state field " + name + " is missing");
    }
    const Field& f = it->second;
    if (f.kind != kind_of<T>() || f.rows != rows || (!any_cols && f.cols != cols)) {
      throw std::runtime_error(path + ": state field " + name + " has the wrong type or shape");
    }
    return f;
  }
  template <class T>
  void copy(const Field& f, T* out) {
    if (!f.bytes.empty()) {
      std::memcpy(out, f.bytes.data(), f.bytes.size());
    }
  }
  void operator()(const char* name, bool& x) {
    std::uint8_t b = 0;
    copy(take<std::uint8_t>(name, 1, 1, false), &b);
    x = b != 0;
  }
  void operator()(const char* name, double& x) { copy(take<double>(name, 1, 1, false), &x); }
  void operator()(const char* name, std::int64_t& x) {
    copy(take<std::int64_t>(name, 1, 1, false), &x);
  }
  void operator()(const char* name, Eigen::Vector3d& x) {
    copy(take<double>(name, 3, 1, false), x.data());
  }
  void operator()(const char* name, Eigen::VectorXd& x) {
    const auto it = fields.find(name);
    const std::uint64_t rows = it == fields.end() ? 0 : it->second.rows;
    const Field& f = take<double>(name, rows, 1, false);
    x.resize(static_cast<Eigen::Index>(f.rows));
    copy(f, x.data());
  }
  void operator()(const char* name, Eigen::Matrix3Xd& x) {
    const Field& f = take<double>(name, 3, 0, true);
    x.resize(3, static_cast<Eigen::Index>(f.cols));
    copy(f, x.data());
  }
  template <class T>
  void operator()(const char* name, std::vector<T>& x) {
    const auto it = fields.find(name);
    const std::uint64_t rows = it == fields.end() ? 0 : it->second.rows;
    const Field& f = take<T>(name, rows, 1, false);
    x.resize(f.rows);
    copy(f, x.data());
  }
};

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

void write_state_file(const std::string& path, State state) {
  Collector collector;
  state.visit(collector);
  std::ostringstream out;
  out.write(kMagic, sizeof kMagic);
  put(out, kVersion);
  put(out, static_cast<std::uint32_t>(collector.fields.size()));
  for (const auto& [name, f] : collector.fields) {
    put(out, static_cast<std::uint16_t>(name.size()));
    out.write(name.data(), static_cast<std::streamsize>(name.size()));
    put(out, f.kind);
    put(out, f.rows);
    put(out, f.cols);
    out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
  }
  const std::string bytes = out.str();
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

State read_state_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path + ": cannot open state file");
  }
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0, std::ios::beg);
  char magic[sizeof kMagic] = {};
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(path + ": not a jamcampaign state file");
  }
  if (get<std::uint32_t>(in, path) != kVersion) {
    throw std::runtime_error(path + ": unsupported state file version");
  }
  const auto count = get<std::uint32_t>(in, path);
  std::map<std::string, Field> fields;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::string name(get<std::uint16_t>(in, path), '\0');
    if (!in.read(name.data(), static_cast<std::streamsize>(name.size()))) {
      throw std::runtime_error(path + ": truncated state file");
    }
    Field f;
    f.kind = get<Kind>(in, path);
    f.rows = get<std::uint64_t>(in, path);
    f.cols = get<std::uint64_t>(in, path);
    if (f.kind != Kind::f64 && f.kind != Kind::i64 && f.kind != Kind::i32 && f.kind != Kind::u8) {
      throw std::runtime_error(path + ": state field " + name + " has an unknown element type");
    }
    const std::size_t width = f.kind == Kind::u8 ? 1 : (f.kind == Kind::i32 ? 4 : 8);
    const std::uint64_t remaining = file_size - static_cast<std::uint64_t>(in.tellg());
    if (f.rows > remaining || f.cols > remaining ||
        (f.rows > 0 && f.cols > remaining / f.rows / width)) {
      throw std::runtime_error(path + ": state field " + name +
                               " claims more bytes than the file holds (truncated or corrupt)");
    }
    f.bytes.resize(f.rows * f.cols * width);
    if (!in.read(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()))) {
      throw std::runtime_error(path + ": truncated state file (field " + name + ")");
    }
    fields.emplace(std::move(name), std::move(f));
  }
  State state;
  Filler filler{path, fields};
  state.visit(filler);
  try {
    state.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return state;
}

}  // namespace jam::core
