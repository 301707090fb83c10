#include "run/store_path.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace jam::campaign {

std::string resolved_store_path(const std::string& store_path) {
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(store_path, error);
  if (error) {
    throw std::runtime_error(store_path + ": cannot resolve the store's path: " + error.message());
  }
  return resolved.string();
}

}  // namespace jam::campaign
