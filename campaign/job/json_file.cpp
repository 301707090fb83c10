#include "job/json_file.hpp"
#include "io/regular_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

namespace jam::campaign {

namespace {

// "line L, column C" of the first occurrence of token in text ("" when it is not there).
std::string place_of(const std::string& text, const std::string& token) {
  const std::size_t at = token.empty() ? std::string::npos : text.find(token);
  if (at == std::string::npos) {
    return "";
  }
  const std::size_t line_start = text.rfind('\n', at);
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Where the nesting of arrays and objects first passes limit (brackets in strings left out);
// npos when it never does. nlohmann's parser recurses once a level: a file nested 100 000 deep
// would overflow the stack instead of being refused.
std::size_t too_deep(const std::string& text, std::size_t limit) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) {
        return k;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

nlohmann::json read_json_file(const std::string& path) {
  if (const std::string wrong = core::not_a_regular_file(path); !wrong.empty()) {
    throw std::invalid_argument(wrong + ": refused as a JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path + ": cannot open the file");
  }
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  if (const std::size_t at = too_deep(text, max_json_depth); at != std::string::npos) {
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    throw std::invalid_argument(path + ": line " + std::to_string(line) +
                                ": arrays and objects nested more than " +
                                std::to_string(max_json_depth) + " deep");
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double: nlohmann names it in quotes but gives no place.
    const std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::string token =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::string place = place_of(text, token);
    throw std::invalid_argument(path + ": " + (place.empty() ? "" : place + ": ") + "the number " +
                                token + " is out of the range of a double: " + what);
  }
}

}  // namespace jam::campaign
