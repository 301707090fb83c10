#pragma once
/// @file
/// A JSON file read whole, with errors that name the file and the place.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace jam::campaign {

/// How deep arrays and objects may nest in a file read_json_file reads (a campaign needs 8).
inline constexpr std::size_t max_json_depth = 256;

/// The JSON in the file at path. Throws std::invalid_argument naming the file for one that
/// cannot be read or is not a regular file (a FIFO would block the open), the line for arrays
/// and objects nested deeper than max_json_depth, and the line and column for text that is not
/// JSON or a number no double holds (1e999).
nlohmann::json read_json_file(const std::string& path);

}  // namespace jam::campaign
