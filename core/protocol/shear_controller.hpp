#pragma once
/// @file
/// Isochoric shear as a controller (ShearStage): the b path at constant volume until the
/// critical state (stationary), liquefaction, or the largest axial strain.

#include <cstdint>
#include <optional>
#include <vector>

#include "protocol/stage_context.hpp"
#include "protocol/stages.hpp"

namespace jam::core {

/// Where a shear test is: the samples of the last stationarity window.
struct ShearProgress {
  std::vector<double> sample_strain;      ///< ε_1 of the stage
  std::vector<double> sample_pressure;    ///< p/E
  std::vector<double> sample_deviatoric;  ///< q/E

  /// Calls v(name, field) for every field (job-state files).
  template <class Visitor>
  void visit(Visitor& v) {
    v("progress/sample_strain", sample_strain);
    v("progress/sample_pressure", sample_pressure);
    v("progress/sample_deviatoric", sample_deviatoric);
  }
};

/// Advances a shear test by at most budget steps; its outcome (stationary, liquefied,
/// maximum_strain) once it has ended.
std::optional<StageOutcome> advance(const ShearStage& stage, ShearProgress& progress,
                                    StageContext& context, std::int64_t& budget);

}  // namespace jam::core
