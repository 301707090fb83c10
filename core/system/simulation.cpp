#include "system/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contact/force_loop.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/time_step.hpp"
#include "observe/coordination.hpp"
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
      health_(state.health),
      step_(state.step),
      time_(state.time),
      reference_energy_(state.reference_energy),
      has_reference_energy_(state.has_reference_energy),
      loaded_since_check_(state.loaded_since_check),
      steps_since_check_(state.steps_since_check),
      growing_checks_(state.growing_checks) {
  state.validate();
  material_.validate("state material");
  cell_.set_strain_rate(state.strain_rate);
  particles_.position = state.position;
  particles_.velocity = state.velocity;
  particles_.spin = state.spin;
  particles_.radius = state.radius;
  particles_.mass = state.mass;
  particles_.id = state.id;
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
  s.health = health_;
  s.reference_lengths = cell_.reference_lengths();
  s.strain = cell_.strain();
  s.strain_rate = cell_.strain_rate();
  s.position = particles_.position;
  s.velocity = particles_.velocity;
  s.spin = particles_.spin;
  s.radius = particles_.radius;
  s.mass = particles_.mass;
  s.id = particles_.id;
  s.neighbors = neighbors_.snapshot();
  s.step = step_;
  s.time = time_;
  s.reference_energy = reference_energy_;
  s.has_reference_energy = has_reference_energy_;
  s.loaded_since_check = loaded_since_check_;
  s.steps_since_check = steps_since_check_;
  s.growing_checks = growing_checks_;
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
    packing_time_step_ = jam::core::packing_time_step(
        material_, particles_, at, lengths,
        touching_pairs(at, particles_.radius, lengths, neighbors_), scene_.friction,
        forced_time_step_ ? 0.0 : requested_time_step_);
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
  loaded_since_check_ = true;
  update_time_step();  // friction stiffens every contact's tangential-rotational mode
}

void Simulation::set_health_limits(const HealthLimits& limits) {
  if (limits.interval < 1 || !(limits.largest_overlap > 0.0) || !(limits.energy_growth >= 0.0) ||
      limits.energy_growth_checks < 1) {
    throw std::invalid_argument(
        "options.health: expected interval >= 1, largest_overlap > 0, energy_growth >= 0, "
        "energy_growth_checks >= 1");
  }
  health_ = limits;
}

Particles& Simulation::mutable_particles() {
  loaded_since_check_ = true;
  return particles_;
}

void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) {
    // The first step of a run without a reference energy is a check, so that a blow-up within
    // the first interval is measured against the state it started from.
    if (!has_reference_energy_ || steps_since_check_ + 1 >= health_.interval) {
      step_observed();
    } else {
      advance<false>(nullptr);
      ++steps_since_check_;
    }
  }
}

Observation Simulation::step_observed() {
  Observation observation;
  advance<true>(&observation);
  steps_since_check_ = 0;
  check_health(observation);
  return observation;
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
  ContactSums sums;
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
    o.coordination = coordination(particles_.size(), sums.contacts);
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
    loaded_since_check_ = true;
  }
}

void Simulation::check_health(const Observation& o) {
  const bool finite = particles_.position.allFinite() && particles_.velocity.allFinite() &&
                      particles_.spin.allFinite() && o.stress.allFinite() &&
                      std::isfinite(o.kinetic_energy()) && std::isfinite(o.elastic_energy);
  if (!finite) {
    throw NumericalBlowUp("non-finite positions, velocities, spins, stress or energy", o.step);
  }
  if (o.largest_overlap > health_.largest_overlap) {
    std::ostringstream msg;
    msg << "an overlap of " << o.largest_overlap << " of the contact distance exceeds the limit "
        << health_.largest_overlap;
    throw NumericalBlowUp(msg.str(), o.step);
  }
  const double energy = o.kinetic_energy() + o.elastic_energy;
  // Without deformation or a change of the law no work enters, so energy can only decay; the
  // floor is the energy of overlaps of 1e-9 contact distance per grain.
  const double diameter = 2.0 * particles_.radius.maxCoeff();
  const double floor = 0.5 * material_.normal_stiffness(diameter, diameter) *
                       std::pow(1e-9 * diameter, 2) * static_cast<double>(particles_.size());
  const bool grew = has_reference_energy_ && !loaded_since_check_ &&
                    energy > (1.0 + health_.energy_growth) * reference_energy_ + floor;
  growing_checks_ = grew ? growing_checks_ + 1 : 0;
  const bool jumped = has_reference_energy_ && !loaded_since_check_ &&
                      energy > health_.energy_jump * reference_energy_ + floor;
  if (jumped || growing_checks_ >= health_.energy_growth_checks) {
    std::ostringstream msg;
    msg << "kinetic + elastic energy grew from " << reference_energy_ << " J to " << energy
        << " J without any load";
    if (!jumped) {
      msg << ", by more than " << 100.0 * health_.energy_growth << " % at each of "
          << growing_checks_ << " consecutive checks";
    }
    throw NumericalBlowUp(msg.str(), o.step);
  }
  reference_energy_ = energy;
  has_reference_energy_ = true;
  loaded_since_check_ = !cell_.strain_rate().isZero(0.0);
}

}  // namespace jam::core
