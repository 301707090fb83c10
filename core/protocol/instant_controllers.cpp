#include "protocol/instant_controllers.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace jam::core {

namespace {

// A uniform double in [0, 1) from 53 random bits: the same on every platform, unlike
// std::uniform_real_distribution.
double unit_interval(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

}  // namespace

std::optional<StageOutcome> advance(const InsertStage& stage, StageContext& context) {
  const Job& job = context.job();
  const double grain_volume = std::numbers::pi * std::pow(job.material.diameter, 3) / 6.0;
  const auto count = static_cast<Eigen::Index>(
      std::llround(stage.solid_fraction * std::pow(stage.side, 3) / grain_volume));
  std::mt19937_64 random(stage.seed);
  Eigen::Matrix3Xd centres(3, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    for (int a = 0; a < 3; ++a) {
      centres(a, i) = stage.side * unit_interval(random);
    }
  }
  context.emplace_specimen(Particles::at_rest(centres, job.material),
                           PeriodicCell(Eigen::Vector3d::Constant(stage.side)), job.material,
                           job.options);
  return StageOutcome{StageKind::insert, Outcome::inserted, context.clock().steps_in_stage};
}

std::optional<StageOutcome> advance(const SetFrictionStage& stage, StageContext& context) {
  context.specimen().set_friction(stage.friction);
  return StageOutcome{StageKind::set_friction, Outcome::done, context.clock().steps_in_stage};
}

std::optional<StageOutcome> advance(const SaveStage& stage, StageContext& context) {
  context.result().specimens.push_back({stage.name, context.specimen().save()});
  return StageOutcome{StageKind::save, Outcome::saved, context.clock().steps_in_stage};
}

}  // namespace jam::core
