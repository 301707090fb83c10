#pragma once
/// @file
/// The stages that take no steps, as controllers: insert (creates the simulation), set_friction
/// and save. Each ends at once.

#include <cstdint>
#include <optional>

#include "protocol/stage_context.hpp"
#include "protocol/stages.hpp"

namespace jam::core {

/// Places N = round(φ_0·L³/V_grain) grains uniformly at random (a pure function of the seed) in
/// a cube of side L and creates the simulation; outcome inserted.
std::optional<StageOutcome> advance(const InsertStage& stage, StageContext& context);

/// Switches μ; outcome done.
std::optional<StageOutcome> advance(const SetFrictionStage& stage, StageContext& context);

/// Keeps the full state under the stage's name; outcome saved.
std::optional<StageOutcome> advance(const SaveStage& stage, StageContext& context);

}  // namespace jam::core
