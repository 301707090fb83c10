#include "run/step_slice.hpp"

#include <algorithm>

namespace jam::campaign {

std::int64_t next_slice(std::int64_t slice, double seconds) {
  if (seconds > 0.2) {
    return std::max<std::int64_t>(1, slice / 2);
  }
  if (seconds < 0.05) {
    return std::min<std::int64_t>(1'000'000, 2 * slice);
  }
  return slice;
}

}  // namespace jam::campaign
