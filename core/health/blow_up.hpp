#pragma once
/// @file
/// Detection of a numerical blow-up: the run stops with a reason instead of producing numbers.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace jam::core {

/// Raised when a run has become numerically meaningless.
class NumericalBlowUp : public std::runtime_error {
 public:
  NumericalBlowUp(const std::string& reason, std::int64_t step)
      : std::runtime_error("numerical blow-up at step " + std::to_string(step) + ": " + reason),
        step_(step) {}
  /// Step at which it was detected.
  std::int64_t step() const { return step_; }

 private:
  std::int64_t step_;
};

}  // namespace jam::core
