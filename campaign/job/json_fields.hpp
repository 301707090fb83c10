#pragma once
/// @file
/// The one reader of campaign and job files: walks one JSON object, remembers its path and which
/// keys were read, so that every error names the file, the JSON path and what was expected, and
/// an unknown key is refused with the nearest known one ("did you mean ...?").

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace jam::campaign {

/// A campaign or job description that cannot run; the message names the source, the JSON path
/// and what was expected, e.g. "job.json: stages[2].isotropic.strain_rate: expected a non-zero
/// number [1/s]".
class SpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One JSON object being read. Every accessor marks its key as known; finish() refuses the keys
/// that were never asked for.
class JsonFields {
 public:
  /// object at path (dotted, "" for the top level) of source; throws SpecError when it is not an
  /// object.
  JsonFields(const nlohmann::json& object, std::string path, const std::string& source);

  [[noreturn]] void fail(const std::string& at, const std::string& expected) const;

  bool has(const std::string& key) const { return object_.contains(key); }
  /// A finite number passing valid, or fallback when absent.
  double number(const std::string& key, double fallback, const std::function<bool(double)>& valid,
                const std::string& expected);
  /// An integer of at least lowest, or fallback when absent.
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lowest,
                       const std::string& expected);
  /// An integer in [lowest, highest] that must be there.
  std::int64_t required_integer(const std::string& key, std::int64_t lowest, std::int64_t highest);
  bool boolean(const std::string& key, bool fallback);
  /// A non-empty string, or fallback when absent.
  std::string text(const std::string& key, const std::string& fallback);
  /// Any string (empty too), or "" when absent.
  std::string free_text(const std::string& key);
  /// A name of 1 to 48 letters, digits, '_', '.' or '-', not starting with '.' or '-'; required.
  std::string name(const std::string& key);
  /// The value, which must be there.
  const nlohmann::json& required(const std::string& key, const std::string& expected);
  /// The value, or nullptr when absent.
  const nlohmann::json* optional(const std::string& key);
  /// The object under key (an empty one when absent).
  JsonFields object(const std::string& key);

  /// Throws for the first key that was never asked for, with the nearest known key.
  void finish() const;

  /// The path of key below this object.
  std::string at(const std::string& key) const { return join(path_, key); }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  const nlohmann::json* take(const std::string& key);

  const nlohmann::json& object_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> known_;
};

/// The errors of one file, gathered so that a run reports all of them (one per stage, set or
/// settings object, up to kMostSpecErrors lines) instead of the first alone.
class SpecErrors {
 public:
  static constexpr std::size_t kMostSpecErrors = 20;

  /// Runs read(); a SpecError it throws is kept (its lines), and false returned.
  bool attempt(const std::function<void()>& read);
  bool empty() const { return lines_.empty(); }
  /// Throws one SpecError with every line kept, one per line (beyond kMostSpecErrors, how many
  /// more), when there is any.
  void throw_if_any() const;

 private:
  std::vector<std::string> lines_;
  std::size_t hidden_ = 0;  ///< errors an inner reader left out beyond its own limit
};

/// The edit distance (insertions, deletions, substitutions) between two keys.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The known key nearest to key when it is near enough to be a misspelling of it (at most a
/// third of its letters, and at least one, differ), or none.
std::optional<std::string> nearest_key(const std::string& key, const std::set<std::string>& known);

}  // namespace jam::campaign
