#include "plan/content_hash.hpp"

#include <array>

namespace jam::campaign {

namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ull;
constexpr std::uint64_t fnv_prime = 1099511628211ull;

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = fnv_offset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= fnv_prime;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

std::string content_hash(std::string_view bytes) {
  static constexpr std::array<char, 16> digits = {'0', '1', '2', '3', '4', '5', '6', '7',
                                                  '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  std::uint64_t h = fnv1a(bytes);
  std::string text(16, '0');
  for (int k = 15; k >= 0; --k) {
    text[static_cast<std::size_t>(k)] = digits[h & 0xfu];
    h >>= 4;
  }
  return text;
}

double seeded_draw(std::uint64_t seed, std::string_view set, std::string_view parameter,
                   std::uint64_t index) {
  std::uint64_t h = fnv1a(std::to_string(seed));
  h = fnv1a("\x1f", h);
  h = fnv1a(set, h);
  h = fnv1a("\x1f", h);
  h = fnv1a(parameter, h);
  h = fnv1a("\x1f", h);
  h = fnv1a(std::to_string(index), h);
  return static_cast<double>(splitmix64(h) >> 11) * 0x1.0p-53;
}

std::string job_hash(const nlohmann::json& job, const nlohmann::json& start, int results_version) {
  nlohmann::json identity = {{"job", job}, {"start", start}};
  if (results_version >= 2) {
    identity["results_version"] = results_version;
  }
  return content_hash(identity.dump());
}

}  // namespace jam::campaign
