#pragma once
/// @file
/// An enumeration's names as a table, read both ways: how enumerations get their names at the
/// program's edges (files, the store, reports) without a switch per direction.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace jam::core {

/// Each enumerator with its name.
template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char*>, N>;

/// The name of value in table, or fallback when it has none.
template <class Enum, std::size_t N>
const char* name_in(const NameTable<Enum, N>& table, Enum value, const char* fallback) {
  for (const auto& [entry, name] : table) {
    if (entry == value) {
      return name;
    }
  }
  return fallback;
}

/// The enumerator named name in table, or none.
template <class Enum, std::size_t N>
std::optional<Enum> named_in(const NameTable<Enum, N>& table, const std::string& name) {
  for (const auto& [entry, text] : table) {
    if (name == text) {
      return entry;
    }
  }
  return std::nullopt;
}

}  // namespace jam::core
