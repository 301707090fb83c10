#pragma once
/// @file
/// How many steps a job runs between looks at the clock and at stop requests: about 0.1 s of
/// stepping whatever the specimen's size, so that SIGTERM is honoured within about 0.2 s, or one
/// step where a single step takes longer. Slicing changes no result.

#include <cstdint>

namespace jam::campaign {

/// The first slice of a job: one step, doubled from there (a few dozen looks at the clock).
inline constexpr std::int64_t kFirstSlice = 1;

/// The next slice after one of `slice` steps took `seconds` of wall time: halved above 0.2 s,
/// doubled below 0.05 s (up to a million steps), else the same.
std::int64_t next_slice(std::int64_t slice, double seconds);

}  // namespace jam::campaign
