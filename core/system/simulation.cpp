#include "system/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contact/force_loop.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/time_step.hpp"
#include "observe/coordination.hpp"
#include "observe/fabric.hpp"
#include "observe/stress_invariants.hpp"

namespace jam::core {

Simulation::Simulation(Particles particles, PeriodicCell cell, Material material,
                       SimulationOptions options)
    : particles_(std::move(particles)),
      cell_(std::move(cell)),
      material_(material),
      forced_time_step_(options.force_time_step),
      spatial_sort_(options.spatial_sort) {
  material_.validate();
  if (!(options.skin >= 0.0) || !std::isfinite(options.skin)) {
    throw std::invalid_argument("options.skin: expected a non-negative fraction of the diameter");
  }
  if (!(options.safety_factor > 0.0 && options.safety_factor <= 1.0)) {
    throw std::invalid_argument("options.safety_factor: expected a value in (0, 1]");
  }
  set_health_limits(options.health);  // one validation of every limit
  if (particles_.size() > 0) {
    neighbors_ = NeighborList(options.skin * 2.0 * particles_.radius.maxCoeff());
  }
  configure_scene();
  if (options.time_step > 0.0) {
    requested_time_step_ = options.time_step;
  } else {
    // The automatic step includes the tangential–rotational mode even at μ = 0, so that a
    // protocol may switch friction on without the step becoming unstable.
    requested_time_step_ = options.safety_factor * critical_time_step(material_, particles_, true);
  }
  require_stable_time_step();
  update_time_step();
}

Simulation::Simulation(const State& state)
    : cell_(state.reference_lengths, state.strain),
      material_(state.material),
      requested_time_step_(state.time_step),
      forced_time_step_(state.forced_time_step),
      spatial_sort_(state.spatial_sort),
      health_(state.health, state.health_history),
      step_(state.step),
      time_(state.time) {
  state.validate();
  material_.validate("state material");
  cell_.set_strain_rate(state.strain_rate);
  static_cast<GrainFields&>(particles_) = state;
  particles_.force = Eigen::Matrix3Xd::Zero(3, particles_.size());
  particles_.torque = Eigen::Matrix3Xd::Zero(3, particles_.size());
  particles_.update_inverses();
  neighbors_ = NeighborList::from_snapshot(state.neighbors, particles_);
  configure_scene();
  update_time_step();  // the same limit as at the last rebuild: it depends on the list only
}

State Simulation::save() const {
  State s;
  s.material = material_;
  s.time_step = requested_time_step_;
  s.forced_time_step = forced_time_step_;
  s.spatial_sort = spatial_sort_;
  s.health = health_.limits();
  s.reference_lengths = cell_.reference_lengths();
  s.strain = cell_.strain();
  s.strain_rate = cell_.strain_rate();
  static_cast<GrainFields&>(s) = particles_;
  s.neighbors = neighbors_.snapshot();
  s.step = step_;
  s.time = time_;
  s.health_history = health_.history();
  return s;
}

void Simulation::configure_scene() {
  scene_ = Scene::of(material_, particles_);
  if (scene_.uniform && particles_.size() > 0) {
    uniform_constants_ = pair_constants(material_, particles_.radius[0], particles_.radius[0],
                                        particles_.mass[0], particles_.mass[0]);
  }
}

double Simulation::stable_time_step() const {
  return critical_time_step(material_, particles_, scene_.friction);
}

void Simulation::require_stable_time_step() const {
  const double limit = stable_time_step();
  if (!(requested_time_step_ > 0.0) || !std::isfinite(requested_time_step_)) {
    throw std::invalid_argument("time step must be positive and finite");
  }
  if (requested_time_step_ > limit && !forced_time_step_) {
    std::ostringstream msg;
    msg << "time step " << requested_time_step_ << " s is above the stable limit " << limit
        << " s of this material and scene (two-grain "
        << (scene_.friction ? "tangential-rotational" : "normal")
        << " mode, damped); choose a smaller step or force it explicitly";
    throw std::invalid_argument(msg.str());
  }
}

void Simulation::update_time_step() {
  // From the list's build positions and lengths, not the current ones, so that a restored state
  // (which keeps the list) finds the same limit bit for bit.
  packing_time_step_ = PackingTimeStep{};
  if (neighbors_.build_count() > 0) {
    const auto& at = neighbors_.build_position();
    const auto& lengths = neighbors_.build_lengths();
    // Exact eigenvalues only where the cheap bound would lower the step: above it, the exact
    // (higher) limit would change nothing.
    touching_pairs(at, particles_.radius, lengths, neighbors_, touching_);
    packing_time_step_ =
        jam::core::packing_time_step(material_, particles_, at, lengths, touching_, scene_.friction,
                                     forced_time_step_ ? 0.0 : requested_time_step_, packing_work_);
  }
  time_step_ = forced_time_step_ ? requested_time_step_
                                 : std::min(requested_time_step_, packing_time_step_.limit);
}

void Simulation::set_strain_rate(const Eigen::Vector3d& strain_rate) {
  if (!strain_rate.allFinite()) {
    throw std::invalid_argument("strain rate must be finite");
  }
  cell_.set_strain_rate(strain_rate);
}

void Simulation::set_friction(double friction) {
  if (!(friction >= 0.0) || !std::isfinite(friction)) {
    throw std::invalid_argument("friction: expected a coefficient >= 0");
  }
  const double previous = material_.friction;
  material_.friction = friction;
  configure_scene();
  try {
    require_stable_time_step();
  } catch (const std::invalid_argument&) {
    material_.friction = previous;  // refused: leave the simulation as it was
    configure_scene();
    throw;
  }
  if (friction == 0.0) {
    neighbors_.clear_history();
  }
  health_.mark_loaded();
  update_time_step();  // friction stiffens every contact's tangential-rotational mode
}

void Simulation::set_health_limits(const HealthLimits& limits) {
  health_.set_limits(limits);
}

Particles& Simulation::mutable_particles() {
  health_.mark_loaded();
  return particles_;
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) {
    if (health_.check_due()) {
      step_observed();
    } else {
      advance<false>(nullptr);
      health_.count_unchecked_step();
    }
  }
}

Observation Simulation::step_observed() {
  Observation observation;
  advance<true>(&observation);
  health_.check(observation, particles_, material_, !cell_.strain_rate().isZero(0.0));
  if (forced_time_step_ && time_step_ > packing_time_step_.limit) {
    HealthMonitor::check_forced_step(observation, time_step_, packing_time_step_.limit);
  }
  return observation;
}

std::vector<ContactRecord> Simulation::contacts() const {
  Particles grains = particles_;
  NeighborList list = neighbors_;
  if (list.needs_rebuild(grains, cell_)) {
    list.build(grains, cell_, false);
  }
  std::vector<ContactRecord> records;
  ContactSums sums;
  sums.records = &records;
  compute_contact_forces(scene_, ForceLoopInput{cell_, material_, uniform_constants_, time_step_},
                         grains, list, &sums);
  return records;
}

template <bool Observe>
void Simulation::advance(Observation* observation) {
  if (neighbors_.needs_rebuild(particles_, cell_)) {
    if (!particles_.position.allFinite()) {  // a rebuild cannot bin a non-finite position
      throw NumericalBlowUp("non-finite grain position at a neighbour rebuild", step_);
    }
    neighbors_.build(particles_, cell_, spatial_sort_);
    update_time_step();
  }
  PeriodicCell next = cell_;
  const Eigen::Vector3d stretch = next.advance(time_step_, neighbors_.minimum_side());
  ContactSums& sums = observed_sums_;
  if constexpr (Observe) {
    sums.clear();
  }
  compute_contact_forces(scene_, ForceLoopInput{cell_, material_, uniform_constants_, time_step_},
                         particles_, neighbors_, Observe ? &sums : nullptr);
  const LeapfrogResult moved =
      leapfrog_step(particles_, time_step_, stretch, scene_.friction, Observe);

  if constexpr (Observe) {
    Observation& o = *observation;
    o.step = step_;
    o.time = time_;
    o.strain = cell_.strain();
    o.lengths = cell_.lengths();
    o.volume = cell_.volume();
    o.solid_fraction = particles_.solid_volume() / o.volume;
    o.stress = sums.force_branch / o.volume;
    o.invariants = stress_invariants(o.stress);
    o.contacts = static_cast<std::int64_t>(sums.contacts.size());
    o.coordination = coordination(particles_.size(), sums.contacts, 4, &load_bearing_);
    o.fabric_anisotropy =
        fabric_anisotropy(contact_fabric(sums.contacts, sums.normals, load_bearing_));
    o.translational_energy = moved.translational_energy;
    o.rotational_energy = moved.rotational_energy;
    o.elastic_energy = sums.elastic_energy;
    o.largest_overlap = sums.largest_overlap;
    o.friction = material_.friction;
    if (o.contacts > 0) {
      o.mean_contact_force = sums.contact_force / static_cast<double>(o.contacts);
      const double mean_net =
          particles_.force.colwise().norm().sum() / static_cast<double>(particles_.size());
      o.unbalanced_force_ratio = o.mean_contact_force > 0.0 ? mean_net / o.mean_contact_force : 0.0;
    }
  }

  cell_ = next;
  neighbors_.advance_bound(moved.largest_displacement, stretch);
  ++step_;
  time_ += time_step_;
  if (!cell_.strain_rate().isZero(0.0)) {
    health_.mark_loaded();
  }
}

}  // namespace jam::core
