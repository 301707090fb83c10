#include "protocol/relax_controller.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace jam::core {

namespace {

// Contacts per grain that make a rigid network of frictional spheres in 3D (d + 1).
constexpr double kIsostaticFrictionalCoordination = 4.0;

// PFC-style local damping after a step (RelaxMethod::local): each velocity component moves
// towards zero by alpha·|F_k|·dt/m, each spin component by alpha·|T_k|·dt/I, never past zero.
void damp_locally(Particles& p, double alpha, double dt) {
  const auto towards_zero = [](double x, double by) {
    return std::copysign(std::max(std::abs(x) - by, 0.0), x);
  };
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double push = alpha * dt * p.inverse_mass(i);
    const double twist = alpha * dt * p.inverse_inertia(i);
    for (Eigen::Index k = 0; k < 3; ++k) {
      p.velocity(k, i) = towards_zero(p.velocity(k, i), push * std::abs(p.force(k, i)));
      p.spin(k, i) = towards_zero(p.spin(k, i), twist * std::abs(p.torque(k, i)));
    }
  }
}

// Scales down every fluctuating velocity that would move its grain more than cap [m] in dt, then
// removes the net momentum the scaling created (contacts conserve momentum; the cap does not, and
// a drift of the whole specimen would be kinetic energy no dashpot can take out).
void cap_displacements(Particles& p, double cap, double dt) {
  const double largest_speed = cap / dt;
  bool scaled = false;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double speed = p.velocity.col(i).norm();
    if (speed > largest_speed) {
      p.velocity.col(i) *= largest_speed / speed;
      scaled = true;
    }
  }
  if (scaled) {
    const Eigen::Vector3d drift = (p.velocity * p.mass).eval() / p.mass.sum();
    p.velocity.colwise() -= drift;
  }
}

// One FIRE velocity update (standard constants; the time step stays fixed).
void fire_step(Particles& p, RelaxProgress& progress) {
  constexpr double kMixingStart = 0.1, kMixingDecay = 0.99;
  constexpr std::int64_t kDelay = 5;
  const double power = (p.force.array() * p.velocity.array()).sum();
  if (power > 0.0) {
    const double speed = p.velocity.norm();
    const double push = p.force.norm();
    if (push > 0.0) {
      p.velocity = (1.0 - progress.fire_mixing) * p.velocity +
                   (progress.fire_mixing * speed / push) * p.force;
    }
    if (++progress.fire_uphill_free > kDelay) {
      progress.fire_mixing *= kMixingDecay;
    }
  } else {
    p.velocity.setZero();
    p.spin.setZero();
    progress.fire_mixing = kMixingStart;
    progress.fire_uphill_free = 0;
  }
}

// The equilibrium reached at a check, if any. Jammed: a load-bearing network in force balance,
// whatever its overlaps: a packing at p' = 0.02 keeps overlaps above `large_overlap`, and the
// cap, which only limits speeds, no longer acts on grains at rest. The network is the grains
// left after rattler removal or, failing that, a mean coordination of at least 4 (the isostatic
// count of frictional spheres): an expanded frictional packing can carry p' = 0.01 at Z = 5 with
// its 4-core gone. Unjammed: no such network, and the grains nearly at rest.
std::optional<Outcome> equilibrium(const RelaxStage& stage, const Observation& o,
                                   const Simulation& sim, double diameter,
                                   std::int64_t steps_in_stage) {
  const double grains = static_cast<double>(sim.particles().size());
  const double rms_speed =
      std::sqrt(2.0 * o.translational_energy / (grains * sim.particles().mass.mean()));
  const bool network =
      o.mean_contact_force > 0.0 &&
      (o.coordination.non_rattlers > 0 || o.coordination.mean >= kIsostaticFrictionalCoordination);
  if (!network && rms_speed / diameter < stage.gas_speed_per_diameter) {
    return Outcome::unjammed;
  }
  if (network && o.unbalanced_force_ratio < stage.force_ratio) {
    return Outcome::jammed;
  }
  if (steps_in_stage >= stage.max_steps) {
    return Outcome::step_limit;
  }
  return std::nullopt;
}

// Opens the relaxation: the overlap limit lifted for the stage (a heavily overlapped insertion
// is expected here), the opening row recorded.
void open_relaxation(const RelaxStage& stage, StageKind kind, RelaxProgress& progress,
                     StageContext& context, std::int64_t& budget) {
  Simulation& sim = context.specimen();
  if (kind == StageKind::relax) {
    sim.set_strain_rate(Eigen::Vector3d::Zero());
    sim.set_friction(stage.friction);
  }
  progress.restore_overlap_limit = sim.health_limits().largest_overlap;
  HealthLimits relaxed = sim.health_limits();
  relaxed.largest_overlap = std::max(relaxed.largest_overlap, 1.0);
  sim.set_health_limits(relaxed);
  const Observation o = context.open_stage(budget);
  progress.capped = o.largest_overlap > stage.large_overlap;
  context.record(o, true);
}

}  // namespace

std::optional<StageOutcome> advance(const RelaxStage& stage, StageKind kind,
                                    RelaxProgress& progress, StageContext& context,
                                    std::int64_t& budget) {
  Simulation& sim = context.specimen();
  if (!context.clock().started) {
    open_relaxation(stage, kind, progress, context, budget);
  }
  const double cap = stage.displacement_cap * context.job().material.diameter;
  while (budget > 0) {
    const double drag = std::exp(-stage.viscous_rate * sim.time_step());
    const std::function<void()> after_each_step = [&] {
      if (stage.method == RelaxMethod::fire) {
        fire_step(sim.mutable_particles(), progress);
      } else if (stage.method == RelaxMethod::viscous) {
        Particles& p = sim.mutable_particles();
        p.velocity *= drag;
        p.spin *= drag;
      } else if (stage.method == RelaxMethod::local) {
        damp_locally(sim.mutable_particles(), stage.local_damping, sim.time_step());
      }
      if (progress.capped) {
        cap_displacements(sim.mutable_particles(), cap, sim.time_step());
      }
    };
    const bool per_step = progress.capped || stage.method != RelaxMethod::dynamic;
    const std::optional<Observation> checked = context.advance_to_check(
        stage.check_interval, budget, per_step ? after_each_step : std::function<void()>{});
    if (!checked) {
      continue;
    }
    const Observation& o = *checked;
    context.record(o, false);
    progress.capped = o.largest_overlap > stage.large_overlap;
    const std::optional<Outcome> outcome =
        equilibrium(stage, o, sim, context.job().material.diameter, context.clock().steps_in_stage);
    if (outcome) {
      context.record(o, true);
      if (stage.method == RelaxMethod::fire) {  // a minimiser's velocities mean nothing
        sim.mutable_particles().velocity.setZero();
        sim.mutable_particles().spin.setZero();
      }
      HealthLimits restored = sim.health_limits();
      restored.largest_overlap = progress.restore_overlap_limit;
      sim.set_health_limits(restored);
      return StageOutcome{kind, *outcome, context.clock().steps_in_stage};
    }
  }
  return std::nullopt;
}

}  // namespace jam::core
