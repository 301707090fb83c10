#include "protocol/job_runner.hpp"

#include "protocol/steadiness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace jam::core {

Row Row::of(const Observation& o, double young_modulus, std::int32_t stage) {
  Row r;
  r.step = o.step;
  r.time = o.time;
  r.strain = o.strain;
  r.solid_fraction = o.solid_fraction;
  const Eigen::Matrix3d s = 0.5 * (o.stress + o.stress.transpose()) / young_modulus;
  r.stress = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2)};
  r.pressure = o.invariants.mean / young_modulus;
  r.deviatoric = o.invariants.deviatoric / young_modulus;
  r.coordination = o.coordination.mean;
  r.non_rattler_coordination = o.coordination.non_rattler;
  r.rattler_fraction = o.coordination.rattler_fraction;
  r.kinetic_energy = o.kinetic_energy();
  r.unbalanced_force_ratio = o.unbalanced_force_ratio;
  r.friction = o.friction;
  r.stage = stage;
  return r;
}

const char* first_non_finite(const Row& r) {
  const std::pair<const char*, double> columns[] = {
      {"time", r.time},
      {"strain_1", r.strain[0]},
      {"strain_2", r.strain[1]},
      {"strain_3", r.strain[2]},
      {"solid_fraction", r.solid_fraction},
      {"stress_xx", r.stress[0]},
      {"stress_yy", r.stress[1]},
      {"stress_zz", r.stress[2]},
      {"stress_xy", r.stress[3]},
      {"stress_xz", r.stress[4]},
      {"stress_yz", r.stress[5]},
      {"p", r.pressure},
      {"q", r.deviatoric},
      {"z", r.coordination},
      {"z4", r.non_rattler_coordination},
      {"rattler_fraction", r.rattler_fraction},
      {"kinetic_energy", r.kinetic_energy},
      {"unbalanced_force_ratio", r.unbalanced_force_ratio},
      {"friction", r.friction}};
  for (const auto& [name, value] : columns) {
    if (!std::isfinite(value)) {
      return name;
    }
  }
  return nullptr;
}

namespace {

// A uniform double in [0, 1) from 53 random bits: the same on every platform, unlike
// std::uniform_real_distribution.
double unit_interval(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

}  // namespace

JobRunner::JobRunner(Job job, std::optional<State> start) : job_(std::move(job)) {
  job_.material.validate("job.material");
  if (start) {
    simulation_.emplace(*start);
  }
  for (std::size_t k = 0; k < job_.stages.size(); ++k) {
    const bool inserts = std::holds_alternative<InsertStage>(job_.stages[k]);
    if (inserts && (k > 0 || start)) {
      throw std::invalid_argument("job.stages[" + std::to_string(k) +
                                  "]: insert must be the first stage of a job without a "
                                  "starting specimen");
    }
    if (k == 0 && !inserts && !start) {
      throw std::invalid_argument(
          "job.stages[0]: a job without a starting specimen must begin "
          "with insert");
    }
  }
}

JobRunner::JobRunner(Job job, const JobState& state)
    : job_(std::move(job)), progress_(state.progress), result_(state.result) {
  if (state.simulation) {
    simulation_.emplace(*state.simulation);
  }
}

JobState JobRunner::save() const {
  JobState s;
  if (simulation_) {
    s.simulation = simulation_->save();
  }
  s.progress = progress_;
  s.result = result_;
  return s;
}

Simulation& JobRunner::specimen() {
  if (!simulation_) {
    throw std::logic_error("job stage needs a specimen but none exists");
  }
  return *simulation_;
}

bool JobRunner::run(std::int64_t step_budget) {
  while (!result_.finished) {
    if (static_cast<std::size_t>(progress_.stage) >= job_.stages.size()) {
      result_.finished = true;
      break;
    }
    const bool ended = advance(step_budget);
    if (!ended && step_budget <= 0) {
      break;
    }
  }
  return result_.finished;
}

void JobRunner::run_to_end() {
  while (!run(std::int64_t{1} << 40)) {
  }
}

bool JobRunner::advance(std::int64_t& budget) {
  const Stage& stage = job_.stages[static_cast<std::size_t>(progress_.stage)];
  if (const auto* insert = std::get_if<InsertStage>(&stage)) {
    return run_insert(*insert);
  }
  if (const auto* relax = std::get_if<RelaxStage>(&stage)) {
    if (!progress_.started) {
      specimen().set_strain_rate(Eigen::Vector3d::Zero());
      specimen().set_friction(relax->friction);
    }
    return run_relax(*relax, budget, "relax");
  }
  if (const auto* set = std::get_if<SetFrictionStage>(&stage)) {
    specimen().set_friction(set->friction);
    end_stage("set_friction", "done");
    return true;
  }
  if (const auto* isotropic = std::get_if<IsotropicStage>(&stage)) {
    return run_isotropic(*isotropic, budget);
  }
  if (const auto* shear = std::get_if<ShearStage>(&stage)) {
    return run_shear(*shear, budget);
  }
  const auto& save = std::get<SaveStage>(stage);
  result_.specimens.push_back({save.name, specimen().save()});
  end_stage("save", "saved");
  return true;
}

bool JobRunner::run_insert(const InsertStage& stage) {
  const double grain_volume = std::numbers::pi * std::pow(job_.material.diameter, 3) / 6.0;
  const auto count = static_cast<Eigen::Index>(
      std::llround(stage.solid_fraction * std::pow(stage.side, 3) / grain_volume));
  std::mt19937_64 random(stage.seed);
  Eigen::Matrix3Xd centres(3, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    for (int a = 0; a < 3; ++a) {
      centres(a, i) = stage.side * unit_interval(random);
    }
  }
  simulation_.emplace(Particles::at_rest(centres, job_.material),
                      PeriodicCell(Eigen::Vector3d::Constant(stage.side)), job_.material,
                      job_.options);
  end_stage("insert", "inserted " + std::to_string(count) + " grains");
  return true;
}

void JobRunner::record(const Observation& o, bool force) {
  const double moved = (o.strain - progress_.last_row_strain).cwiseAbs().maxCoeff();
  const Recording& rec = job_.recording;
  const bool due =
      force || (rec.strain_interval > 0.0 && moved >= rec.strain_interval) ||
      (rec.time_interval > 0.0 && o.time - progress_.last_row_time >= rec.time_interval);
  if (!due || (!result_.rows.empty() && result_.rows.back().step == o.step)) {
    return;
  }
  const Row row =
      Row::of(o, job_.material.young_modulus, static_cast<std::int32_t>(progress_.stage));
  if (const char* column = first_non_finite(row)) {
    // A number that is not finite is never recorded: the job fails with its reason.
    throw NumericalBlowUp("non-finite recorded value " + std::string(column) + " in stage " +
                              std::to_string(progress_.stage),
                          o.step);
  }
  if (static_cast<std::int64_t>(result_.rows.size()) >= rec.max_rows) {
    throw std::runtime_error("more than recording.max_rows = " + std::to_string(rec.max_rows) +
                             " rows at step " + std::to_string(o.step) + " (stage " +
                             std::to_string(progress_.stage) +
                             "): record less often (a larger recording.strain_interval or "
                             "time_interval)");
  }
  result_.rows.push_back(row);
  progress_.last_row_strain = o.strain;
  progress_.last_row_time = o.time;
}

void JobRunner::end_stage(const char* name, const std::string& outcome) {
  result_.outcomes.push_back({name, outcome, progress_.steps_in_stage});
  const std::int64_t next = progress_.stage + 1;
  progress_ = StageProgress{};
  progress_.stage = next;
  if (!result_.rows.empty()) {
    progress_.last_row_strain = result_.rows.back().strain;
    progress_.last_row_time = result_.rows.back().time;
  }
}

namespace {

// Contacts per grain that make a rigid network of frictional spheres in 3D (d + 1).
constexpr double kIsostaticFrictionalCoordination = 4.0;

// Steps to the next multiple of interval within the stage, at most budget.
std::int64_t steps_to_check(std::int64_t steps_in_stage, std::int64_t interval,
                            std::int64_t budget) {
  const std::int64_t next = (steps_in_stage / interval + 1) * interval;
  return std::min(budget, next - steps_in_stage);
}

// Scales down every fluctuating velocity that would move its grain more than cap [m] in dt, then
// removes the net momentum the scaling created (contacts conserve momentum; the cap does not, and
// a drift of the whole specimen would be kinetic energy no dashpot can take out).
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

}  // namespace

Observation JobRunner::open_stage(std::int64_t& budget) {
  const Observation o = specimen().step_observed();
  ++progress_.steps_in_stage;
  --budget;
  ++result_.steps;
  progress_.started = true;
  progress_.start_strain = o.strain;
  return o;
}

std::optional<Observation> JobRunner::advance_to_check(
    std::int64_t interval, std::int64_t& budget, const std::function<void()>& after_each_step) {
  Simulation& sim = specimen();
  const std::int64_t chunk = steps_to_check(progress_.steps_in_stage, interval, budget);
  const bool reaches_check = (progress_.steps_in_stage + chunk) % interval == 0;
  std::optional<Observation> checked;
  if (after_each_step) {  // step by step
    for (std::int64_t s = 0; s < chunk; ++s) {
      if (reaches_check && s == chunk - 1) {
        checked = sim.step_observed();
      } else {
        sim.run(1);
      }
      after_each_step();
    }
  } else {
    sim.run(reaches_check ? chunk - 1 : chunk);
    if (reaches_check) {
      checked = sim.step_observed();
    }
  }
  progress_.steps_in_stage += chunk;
  budget -= chunk;
  result_.steps += chunk;
  return checked;
}

void JobRunner::fire_step() {
  // Standard FIRE constants; the time step stays fixed.
  constexpr double kMixingStart = 0.1, kMixingDecay = 0.99;
  constexpr std::int64_t kDelay = 5;
  Particles& p = specimen().mutable_particles();
  const double power = (p.force.array() * p.velocity.array()).sum();
  if (power > 0.0) {
    const double speed = p.velocity.norm();
    const double push = p.force.norm();
    if (push > 0.0) {
      p.velocity = (1.0 - progress_.fire_mixing) * p.velocity +
                   (progress_.fire_mixing * speed / push) * p.force;
    }
    if (++progress_.fire_uphill_free > kDelay) {
      progress_.fire_mixing *= kMixingDecay;
    }
  } else {
    p.velocity.setZero();
    p.spin.setZero();
    progress_.fire_mixing = kMixingStart;
    progress_.fire_uphill_free = 0;
  }
}

bool JobRunner::run_relax(const RelaxStage& stage, std::int64_t& budget, const char* name) {
  Simulation& sim = specimen();
  const double cap = stage.displacement_cap * job_.material.diameter;
  if (!progress_.started) {
    // A heavily overlapped insertion is expected here: lift the overlap limit for the stage.
    progress_.restore_overlap_limit = sim.health_limits().largest_overlap;
    HealthLimits relaxed = sim.health_limits();
    relaxed.largest_overlap = std::max(relaxed.largest_overlap, 1.0);
    sim.set_health_limits(relaxed);
    const Observation o = open_stage(budget);
    progress_.capped = o.largest_overlap > stage.large_overlap;
    record(o, true);
  }
  while (budget > 0) {
    const double drag = std::exp(-stage.viscous_rate * sim.time_step());
    const std::function<void()> after_each_step = [&] {
      if (stage.method == RelaxMethod::fire) {
        fire_step();
      } else if (stage.method == RelaxMethod::viscous) {
        Particles& p = sim.mutable_particles();
        p.velocity *= drag;
        p.spin *= drag;
      } else if (stage.method == RelaxMethod::local) {
        damp_locally(sim.mutable_particles(), stage.local_damping, sim.time_step());
      }
      if (progress_.capped) {
        cap_displacements(sim.mutable_particles(), cap, sim.time_step());
      }
    };
    const bool per_step = progress_.capped || stage.method != RelaxMethod::dynamic;
    const std::optional<Observation> checked = advance_to_check(
        stage.check_interval, budget, per_step ? after_each_step : std::function<void()>{});
    if (!checked) {
      continue;
    }
    const Observation& o = *checked;
    record(o, false);
    progress_.capped = o.largest_overlap > stage.large_overlap;
    const double grains = static_cast<double>(sim.particles().size());
    const double rms_speed =
        std::sqrt(2.0 * o.translational_energy / (grains * sim.particles().mass.mean()));
    std::string outcome;
    // Jammed: a load-bearing network in force balance, whatever its overlaps: a packing at
    // p' = 0.02 keeps overlaps above `large_overlap`, and the cap, which only limits speeds, no
    // longer acts on grains at rest. The network is the grains left after rattler removal or,
    // failing that, a mean coordination of at least 4 (the isostatic count of frictional
    // spheres): an expanded frictional packing can carry p' = 0.01 at Z = 5 with its 4-core gone.
    // Unjammed: no such network, and the grains nearly at rest.
    const bool network =
        o.mean_contact_force > 0.0 && (o.coordination.non_rattlers > 0 ||
                                       o.coordination.mean >= kIsostaticFrictionalCoordination);
    if (!network && rms_speed / job_.material.diameter < stage.gas_speed_per_diameter) {
      outcome = "unjammed";
    } else if (network && o.unbalanced_force_ratio < stage.force_ratio) {
      outcome = "jammed";
    } else if (progress_.steps_in_stage >= stage.max_steps) {
      outcome = "step_limit";
    }
    if (!outcome.empty()) {
      record(o, true);
      if (stage.method == RelaxMethod::fire) {  // a minimiser's velocities mean nothing
        sim.mutable_particles().velocity.setZero();
        sim.mutable_particles().spin.setZero();
      }
      HealthLimits restored = sim.health_limits();
      restored.largest_overlap = progress_.restore_overlap_limit;
      sim.set_health_limits(restored);
      end_stage(name, outcome);
      return true;
    }
  }
  return false;
}

bool JobRunner::run_isotropic(const IsotropicStage& stage, std::int64_t& budget) {
  Simulation& sim = specimen();
  if (progress_.phase == 1) {
    return run_relax(stage.relax, budget, "isotropic_relax");
  }
  // A target pressure on the far side of the loading (a compression that starts above it, an
  // expansion that starts below it) is already passed: the stage ends at its first check.
  const auto outcome_of = [&](const Observation& o) -> std::string {
    const double pressure = o.invariants.mean / job_.material.young_modulus;
    if (stage.target_solid_fraction > 0.0 &&
        (stage.strain_rate > 0.0 ? o.solid_fraction >= stage.target_solid_fraction
                                 : o.solid_fraction <= stage.target_solid_fraction)) {
      return "target_solid_fraction";
    }
    if (stage.target_pressure > 0.0 && progress_.pressure_side * stage.strain_rate >= 0.0) {
      return "target_pressure_passed";
    }
    if (stage.target_pressure > 0.0 &&
        (pressure - stage.target_pressure) * progress_.pressure_side <= 0.0) {
      return "target_pressure";
    }
    if (stage.target_strain > 0.0 &&
        std::abs(o.strain.sum() - progress_.start_strain.sum()) >= stage.target_strain) {
      return "target_strain";
    }
    if (o.solid_fraction <= stage.minimum_solid_fraction ||
        o.solid_fraction >= stage.maximum_solid_fraction) {
      return "solid_fraction_limit";
    }
    if (progress_.steps_in_stage >= stage.max_steps) {
      return "step_limit";
    }
    return "";
  };
  if (!progress_.started) {
    sim.set_strain_rate(Eigen::Vector3d::Constant(stage.strain_rate));
    const Observation o = open_stage(budget);
    progress_.pressure_side =
        o.invariants.mean / job_.material.young_modulus - stage.target_pressure;
    record(o, true);
  }
  while (budget > 0) {
    const std::optional<Observation> checked = advance_to_check(stage.check_interval, budget);
    if (!checked) {
      continue;
    }
    const Observation& o = *checked;
    record(o, false);
    const std::string outcome = outcome_of(o);
    if (outcome.empty()) {
      continue;
    }
    record(o, true);
    sim.set_strain_rate(Eigen::Vector3d::Zero());
    if (!stage.relax_after) {
      end_stage("isotropic", outcome);
      return true;
    }
    // Relax at constant volume and the current friction, then end the stage.
    const std::int64_t steps = progress_.steps_in_stage;
    progress_.phase = 1;
    progress_.started = false;
    progress_.steps_in_stage = 0;
    result_.outcomes.push_back({"isotropic", outcome, steps});
    return run_relax(stage.relax, budget, "isotropic_relax");
  }
  return false;
}

bool JobRunner::run_shear(const ShearStage& stage, std::int64_t& budget) {
  Simulation& sim = specimen();
  if (!progress_.started) {
    const ShearRates rates = shear_rates(stage.b, stage.axial_rate);
    sim.set_strain_rate(Eigen::Vector3d(rates.axial, rates.intermediate, rates.lateral));
    const Observation o = open_stage(budget);
    record(o, true);
  }
  while (budget > 0) {
    const std::optional<Observation> checked = advance_to_check(stage.check_interval, budget);
    if (!checked) {
      continue;
    }
    const Observation& o = *checked;
    record(o, false);
    const double axial = o.strain[0] - progress_.start_strain[0];
    progress_.sample_strain.push_back(axial);
    progress_.sample_pressure.push_back(o.invariants.mean / job_.material.young_modulus);
    progress_.sample_deviatoric.push_back(o.invariants.deviatoric / job_.material.young_modulus);
    // Keep the samples of the last window only.
    std::size_t first = 0;
    while (first < progress_.sample_strain.size() &&
           progress_.sample_strain[first] < axial - stage.window) {
      ++first;
    }
    for (auto* v :
         {&progress_.sample_strain, &progress_.sample_pressure, &progress_.sample_deviatoric}) {
      v->erase(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(first));
    }
    std::string outcome;
    const bool window_full = !progress_.sample_strain.empty() &&
                             axial - progress_.sample_strain.front() >= 0.9 * stage.window;
    const Steadiness state =
        window_full
            ? steadiness(progress_.sample_strain, progress_.sample_pressure,
                         progress_.sample_deviatoric, stage.tolerance, stage.liquefied_pressure)
            : Steadiness::drifting;
    if (axial >= stage.minimum_axial_strain && state == Steadiness::stationary) {
      outcome = "stationary";
    } else if (axial >= stage.minimum_axial_strain && state == Steadiness::liquefied) {
      outcome = "liquefied";
    } else if (axial >= stage.maximum_axial_strain) {
      outcome = "maximum_strain";
    }
    if (!outcome.empty()) {
      record(o, true);
      sim.set_strain_rate(Eigen::Vector3d::Zero());
      end_stage("shear", outcome);
      return true;
    }
  }
  return false;
}

}  // namespace jam::core
