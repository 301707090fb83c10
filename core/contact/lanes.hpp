#pragma once
/// @file
/// Four pairs at once: a GCC/Clang vector of four doubles, and the few operations the contact
/// law needs written for both a plain double and such a vector, so that the law is stated once
/// and the pair loop evaluates the partners of a grain side by side (AVX2 when compiled for it,
/// two SSE2 halves otherwise; element-wise IEEE arithmetic either way, so the bits are the same).

#include <cmath>
#include <cstdint>

namespace jam::core {

/// Four doubles processed element-wise.
using Lanes = double __attribute__((vector_size(32)));
/// Result of comparing Lanes: all bits set where true.
using LaneMask = std::int64_t __attribute__((vector_size(32)));
/// Width of Lanes.
inline constexpr int kLaneCount = 4;

/// Element-wise choice: a where the mask holds, else b.
inline double select(bool mask, double a, double b) {
  return mask ? a : b;
}
inline Lanes select(LaneMask mask, Lanes a, Lanes b) {
  return mask ? a : b;
}
/// True when the mask holds anywhere.
inline bool any(bool mask) {
  return mask;
}
inline bool any(LaneMask mask) {
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
}
/// Element-wise square root.
inline double square_root(double x) {
  return std::sqrt(x);
}
inline Lanes square_root(Lanes x) {
  return Lanes{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
}
/// A value repeated in every lane (identity for double).
template <class Real>
inline Real broadcast(double x) {
  if constexpr (sizeof(Real) == sizeof(double)) {
    return x;
  } else {
    return Real{x, x, x, x};
  }
}

}  // namespace jam::core
