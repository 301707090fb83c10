#pragma once
/// @file
/// Coordination numbers with iterative rattler removal (SPEC §3).

#include <cstdint>
#include <utility>
#include <vector>

namespace jam::core {

/// Coordination of a contact network.
struct Coordination {
  double mean = 0.0;         ///< Z = M/N, M counting each contact twice
  double non_rattler = 0.0;  ///< Z⁴ = M⁴/N⁴ over grains left after rattler removal (0 if none)
  double rattler_fraction = 0.0;  ///< 1 − N⁴/N
  std::int64_t non_rattlers = 0;  ///< N⁴
};

/// Z and Z⁴ of n grains with the given contacts (pairs of grain indices, each contact once).
/// Rattlers are grains with fewer than minimum_contacts contacts; they and their contacts are
/// removed repeatedly until every remaining grain has at least minimum_contacts. When
/// load_bearing is not null it receives, per grain, 1 for a grain left (load-bearing), 0 for a
/// rattler.
Coordination coordination(std::int64_t n,
                          const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts,
                          int minimum_contacts = 4, std::vector<char>* load_bearing = nullptr);

}  // namespace jam::core
