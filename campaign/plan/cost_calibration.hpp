#pragma once
/// @file
/// The dry-run's cost model refitted from a store: each done job's stages, their measured
/// steps (the store's stage outcomes) against what the model expects of them, and the measured
/// throughput (particle-steps per second of worker time).

#include <ostream>
#include <string>

#include "plan/cost_estimate.hpp"

namespace jam::campaign {

/// Fits the model to the done jobs of the store at store_path: each relaxation kind's mean
/// steps, each loading kind's measured/expected ratio, the throughputs on a packing and relaxing
/// a gas (one for both when the jobs cannot tell them apart; kept as assumed when no
/// job has a wall time). A kind the store has no stage of keeps the calibrated default. With a
/// report, prints the fit and, set by set, the store's particle-steps against the model's
/// before and after the fit. Throws StoreError or CampaignSpecError naming the store.
CostModel calibrate_cost_model(const std::string& store_path, std::ostream* report);

}  // namespace jam::campaign
