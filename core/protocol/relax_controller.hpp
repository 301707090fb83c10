#pragma once
/// @file
/// The relaxation stage as a controller: constant volume and friction until a jammed or an
/// unjammed equilibrium (RelaxStage), by one of the RelaxMethods.

#include <cstdint>
#include <optional>

#include "protocol/stage_context.hpp"
#include "protocol/stages.hpp"

namespace jam::core {

/// Where a relaxation is.
struct RelaxProgress {
  bool capped = true;                  ///< displacement cap in force
  double fire_mixing = 0.1;            ///< FIRE: α
  std::int64_t fire_uphill_free = 0;   ///< FIRE: steps since the power was last ≤ 0
  double restore_overlap_limit = 0.0;  ///< health limit to restore at the end [-]

  /// Calls v(name, field) for every field (job-state files).
  template <class Visitor>
  void visit(Visitor& v) {
    v("progress/capped", capped);
    v("progress/fire_mixing", fire_mixing);
    v("progress/fire_uphill_free", fire_uphill_free);
    v("progress/restore_overlap_limit", restore_overlap_limit);
  }
};

/// Advances a relaxation by at most budget steps; its outcome (jammed, unjammed, step_limit)
/// once it has ended. kind is relax for a stage of its own (which first stops the cell and sets
/// the stage's friction) or isotropic_relax after an isotropic loading.
std::optional<StageOutcome> advance(const RelaxStage& stage, StageKind kind,
                                    RelaxProgress& progress, StageContext& context,
                                    std::int64_t& budget);

}  // namespace jam::core
