#pragma once
/// @file
/// Numbers as the plan and the progress reports print them.

#include <cstdio>
#include <string>

namespace jam::campaign {

/// printf's formatting into a string (at most 511 characters).
template <class... Values>
std::string formatted(const char* pattern, Values... values) {
  char line[512];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

/// A wall time [s] as "45 s", "12.5 min" or "3.2 h".
inline std::string readable_duration(double seconds) {
  if (seconds < 120.0) {
    return formatted("%.0f s", seconds);
  }
  if (seconds < 7200.0) {
    return formatted("%.1f min", seconds / 60.0);
  }
  return formatted("%.1f h", seconds / 3600.0);
}

}  // namespace jam::campaign
