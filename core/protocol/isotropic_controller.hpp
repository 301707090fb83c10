#pragma once
/// @file
/// Isotropic compression or expansion as a controller (IsotropicStage): loading at a constant
/// true strain rate until the first target, then, when asked, a relaxation at constant volume.

#include <cstdint>
#include <optional>

#include "protocol/relax_controller.hpp"

namespace jam::core {

/// Where an isotropic stage is (its relaxation phase keeps a RelaxProgress of its own).
struct IsotropicProgress {
  std::int64_t phase = 0;      ///< 0 loading, 1 relaxing after
  double pressure_side = 0.0;  ///< sign of p' − target at the stage start

  /// Calls v(name, field) for every field (job-state files).
  template <class Visitor>
  void visit(Visitor& v) {
    v("progress/phase", phase);
    v("progress/pressure_side", pressure_side);
  }
};

/// Advances an isotropic stage by at most budget steps; its outcome once it has ended (the
/// loading's, or the relaxation's as isotropic_relax after keeping the loading's).
std::optional<StageOutcome> advance(const IsotropicStage& stage, IsotropicProgress& progress,
                                    RelaxProgress& relaxation, StageContext& context,
                                    std::int64_t& budget);

}  // namespace jam::core
