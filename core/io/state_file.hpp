#pragma once
/// @file
/// A simple self-describing binary file for a State: named, typed, shaped arrays.

#include <string>

#include "io/state.hpp"

namespace jam::core {

/// Writes the state atomically (temporary file, fsync, rename). Throws std::runtime_error naming
/// the path on failure.
void write_state_file(const std::string& path, State state);

/// Reads a state written by write_state_file. Throws std::runtime_error naming the path and the
/// field when the file is not a state file, is truncated, or lacks or mistypes a field.
State read_state_file(const std::string& path);

}  // namespace jam::core
