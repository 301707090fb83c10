#pragma once
/// @file
/// A JSON file read whole, with errors that name the file and the place.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace jam::campaign {

/// The JSON in the file at path. Throws std::invalid_argument naming the file for one that
/// cannot be read, and the line and column too for text that is not JSON or a number no double
/// holds (1e999).
nlohmann::json read_json_file(const std::string& path);

}  // namespace jam::campaign
