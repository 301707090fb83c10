#include "job/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

namespace jam::campaign {

using nlohmann::json;

JsonFields::JsonFields(const json& object, std::string path, const std::string& source)
    : object_(object), path_(std::move(path)), source_(source) {
  if (!object_.is_object()) {
    fail(path_, "an object");
  }
}

void JsonFields::fail(const std::string& at, const std::string& expected) const {
  throw SpecError(source_ + ": " + (at.empty() ? "(top level)" : at) + ": expected " + expected);
}

bool SpecErrors::attempt(const std::function<void()>& read) {
  try {
    read();
    return true;
  } catch (const SpecError& e) {
    static const std::regex more(R"(^\(and ([0-9]+) more errors?\)$)");
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);) {
      std::smatch count;
      if (std::regex_match(line, count, more)) {  // an inner reader's own limit
        hidden_ += std::stoul(count[1].str());
      } else if (!line.empty()) {
        lines_.push_back(line);
      }
    }
    return false;
  }
}

void SpecErrors::throw_if_any() const {
  if (lines_.empty()) {
    return;
  }
  std::string message;
  for (std::size_t k = 0; k < std::min(lines_.size(), kMostSpecErrors); ++k) {
    message += (k ? "\n" : "") + lines_[k];
  }
  const std::size_t more =
      hidden_ + (lines_.size() > kMostSpecErrors ? lines_.size() - kMostSpecErrors : 0);
  if (more > 0) {
    message += "\n(and " + std::to_string(more) + (more == 1 ? " more error)" : " more errors)");
  }
  throw SpecError(message);
}

const json* JsonFields::take(const std::string& key) {
  known_.insert(key);
  const auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

double JsonFields::number(const std::string& key, double fallback,
                          const std::function<bool(double)>& valid, const std::string& expected) {
  const json* v = take(key);
  if (!v) {
    return fallback;
  }
  if (!v->is_number()) {
    fail(at(key), expected);
  }
  const double x = v->get<double>();
  if (!std::isfinite(x) || !valid(x)) {
    fail(at(key), expected);
  }
  return x;
}

namespace {

// The integer a JSON number stands for: an integer, or a float with an integral value that a
// double holds exactly (2e5, 1.0e6: what the JSON Schema's "integer" accepts); none otherwise.
std::optional<std::int64_t> integral_value(const json& v) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      return std::nullopt;
    }
    return v.get<std::int64_t>();
  }
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) <= 9007199254740992.0) {
      return static_cast<std::int64_t>(x);
    }
  }
  return std::nullopt;
}

}  // namespace

std::int64_t JsonFields::integer(const std::string& key, std::int64_t fallback, std::int64_t lowest,
                                 const std::string& expected) {
  const json* v = take(key);
  if (!v) {
    return fallback;
  }
  const std::optional<std::int64_t> n = integral_value(*v);
  if (!n || *n < lowest) {
    fail(at(key), expected);
  }
  return *n;
}

std::int64_t JsonFields::required_integer(const std::string& key, std::int64_t lowest,
                                          std::int64_t highest) {
  const json* v = take(key);
  const std::string expected =
      "an integer from " + std::to_string(lowest) + " to " + std::to_string(highest);
  const std::optional<std::int64_t> n = v ? integral_value(*v) : std::nullopt;
  if (!n || *n < lowest || *n > highest) {
    fail(at(key), expected);
  }
  return *n;
}

bool JsonFields::boolean(const std::string& key, bool fallback) {
  const json* v = take(key);
  if (!v) {
    return fallback;
  }
  if (!v->is_boolean()) {
    fail(at(key), "true or false");
  }
  return v->get<bool>();
}

std::string JsonFields::text(const std::string& key, const std::string& fallback) {
  const json* v = take(key);
  if (!v) {
    return fallback;
  }
  if (!v->is_string() || v->get<std::string>().empty()) {
    fail(at(key), "a non-empty string");
  }
  return v->get<std::string>();
}

std::string JsonFields::free_text(const std::string& key) {
  const json* v = take(key);
  if (!v) {
    return "";
  }
  if (!v->is_string()) {
    fail(at(key), "a string");
  }
  return v->get<std::string>();
}

std::string JsonFields::name(const std::string& key) {
  static const std::regex valid("[A-Za-z0-9_][A-Za-z0-9_.-]{0,47}");
  const json* v = take(key);
  if (!v || !v->is_string() || !std::regex_match(v->get<std::string>(), valid)) {
    fail(at(key),
         "a name of 1 to 48 letters, digits, '_', '.' or '-', not starting with '.' or '-'");
  }
  return v->get<std::string>();
}

const json& JsonFields::required(const std::string& key, const std::string& expected) {
  const json* v = take(key);
  if (!v) {
    fail(at(key), expected + " (missing)");
  }
  return *v;
}

const json* JsonFields::optional(const std::string& key) {
  return take(key);
}

JsonFields JsonFields::object(const std::string& key) {
  static const json empty = json::object();
  const json* v = take(key);
  return JsonFields(v ? *v : empty, at(key), source_);
}

void JsonFields::finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (!known_.contains(key)) {
      const std::optional<std::string> near = nearest_key(key, known_);
      fail(at(key), "no such field here (unknown key" +
                        (near ? "; did you mean \"" + *near + "\"?" : std::string()) + ")");
    }
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> nearest_key(const std::string& key, const std::set<std::string>& known) {
  const std::size_t allowed = std::max<std::size_t>(1, key.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const auto& candidate : known) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace jam::campaign
