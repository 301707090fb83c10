/// @file
/// jambench: throughput of the serial core on a packing (SPEC §6). One JSON line on stdout.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli/usage.hpp"
#include "io/packing_file.hpp"
#include "system/simulation.hpp"
#include "version/build_info.hpp"

namespace {

// Runs steps steps, observing every observe_every (0: never); returns the wall time [s].
double run_timed(jam::core::Simulation& simulation, std::int64_t steps,
                 std::int64_t observe_every) {
  const auto start = std::chrono::steady_clock::now();
  if (observe_every > 0) {
    for (std::int64_t done = 0; done < steps;) {
      const std::int64_t chunk = std::min(observe_every - 1, steps - done);
      simulation.run(chunk);
      done += chunk;
      if (done < steps) {
        simulation.step_observed();
        ++done;
      }
    }
  } else {
    simulation.run(steps);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The JSON line's measurements of the run: N, steps, throughput, contacts, stress, list and time
// steps; after is the state observed after the run.
nlohmann::json measurements(const jam::core::Simulation& simulation,
                            const jam::core::Observation& after, std::int64_t steps, double dt,
                            double seconds) {
  const auto n = simulation.particles().size();
  nlohmann::json out;
  out["N"] = n;
  out["steps"] = steps;
  out["dt"] = dt;
  out["seconds"] = seconds;
  out["particle_steps_per_second"] = static_cast<double>(n) * static_cast<double>(steps) / seconds;
  out["contacts_per_particle"] = after.coordination.mean;
  std::vector<double> stress(9);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      stress[static_cast<std::size_t>(3 * r + c)] = after.stress(r, c);
    }
  }
  out["stress_pa"] = stress;
  out["neighbor_builds"] = simulation.neighbors().build_count();
  out["pairs_per_particle"] =
      static_cast<double>(simulation.neighbors().pair_count()) / static_cast<double>(n);
  out["time_step_in_use"] = simulation.time_step();
  out["pair_time_step"] = simulation.stable_time_step();
  // The exact bound at the last rebuild (the simulation keeps the cheap one where it is enough).
  const jam::core::NeighborList& list = simulation.neighbors();
  const jam::core::PackingTimeStep packing_limit = jam::core::packing_time_step(
      simulation.material(), simulation.particles(), list.build_position(), list.build_lengths(),
      jam::core::touching_pairs(list.build_position(), simulation.particles().radius,
                                list.build_lengths(), list),
      simulation.scene().friction);
  out["packing_time_step"] = packing_limit.limit;
  out["packing_time_step_contacts"] = packing_limit.contacts;
  return out;
}

}  // namespace

// What each exit status means (--help shows it).
constexpr const char* exit_statuses =
    "0 measured (one JSON line); 1 a packing that does not read or a run that "
    "fails; 2 a command-line error.";

int main(int argc, char** argv) {
  CLI::App app{"jambench: particle-steps per second of the jamcampaign core on a packing"};
  jam::cli::describe_program(app, jam::core::version_text("jambench"), exit_statuses);
  std::string packing_path;
  std::int64_t steps = 0;
  double dt = 2e-8;
  std::vector<double> rate{-1.0, 0.0, 1.0};
  double friction = 0.5;
  double damping = 0.2;
  double skin = jam::core::SimulationOptions{}.skin;
  bool no_sort = false;
  std::int64_t observe_every = 0;
  bool force = false;
  bool energy = false;
  app.add_option("--packing", packing_path, "packing file (format of ../shared/bench/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--steps", steps, "number of time steps")->required()->check(CLI::PositiveNumber);
  app.option_defaults()->always_capture_default();  // the options below show their defaults
  app.add_option("--dt", dt, "time step [s]")->check(CLI::PositiveNumber);
  app.add_option("--rate", rate, "true strain rates E1 E2 E3 [1/s], compression positive")
      ->expected(3);
  app.add_option("--mu", friction, "friction coefficient")->check(CLI::NonNegativeNumber);
  app.add_option("--damping", damping, "damping ratio beta_n = beta_t (0 removes the dashpots)")
      ->check(CLI::Range(0.0, 0.999));
  app.add_option("--skin", skin, "neighbour-list skin as a fraction of the diameter")
      ->check(CLI::NonNegativeNumber);
  app.add_flag(
      "--force", force,
      "take --dt as given: above the pair's stable limit, and not lowered to the packing's");
  app.add_flag("--energy", energy,
               "also report kinetic + elastic energy [J] before and after the run, and the "
               "translational and rotational energies [J] after it (one observed step more, "
               "untimed)");
  app.add_flag("--no-sort", no_sort, "do not reorder grains along the cell-list bins");
  app.add_option("--observe-every", observe_every,
                 "also observe (stress, Z, Z4, energies) every K steps, as a recording would")
      ->check(CLI::NonNegativeNumber);
  if (const auto status = jam::cli::parse_command_line(app, argc, argv)) {
    return *status;
  }

  jam::core::Packing packing;
  try {
    packing = jam::core::read_packing_file(packing_path);
  } catch (const std::exception& e) {
    std::cerr << "jambench: " << e.what() << "\n";
    return 2;  // bad input, as in every binary: nothing run
  }
  try {
    jam::core::Material material;
    material.friction = friction;
    material.normal_damping = damping;
    material.tangential_damping = damping;
    jam::core::SimulationOptions options;
    options.time_step = dt;
    options.force_time_step = force;
    options.skin = skin;
    options.spatial_sort = !no_sort;
    jam::core::Simulation simulation(
        jam::core::Particles::at_rest(packing.centres, material),
        jam::core::PeriodicCell(Eigen::Vector3d::Constant(packing.side)), material, options);
    simulation.set_strain_rate(Eigen::Vector3d(rate[0], rate[1], rate[2]));

    double energy_before = 0.0;
    if (energy) {
      const jam::core::Observation before = simulation.step_observed();
      energy_before = before.kinetic_energy() + before.elastic_energy;
    }
    const double seconds = run_timed(simulation, steps, observe_every);
    // The state after the run, observed at the start of one further (untimed) step.
    const jam::core::Observation after = simulation.step_observed();

    nlohmann::json out = measurements(simulation, after, steps, dt, seconds);
    if (energy) {
      out["energy_j"] = {energy_before, after.kinetic_energy() + after.elastic_energy};
      out["translational_energy_j"] = after.translational_energy;
      out["rotational_energy_j"] = after.rotational_energy;
    }
    out["scene"] = {{"friction", simulation.scene().friction},
                    {"damped", simulation.scene().damped},
                    {"uniform", simulation.scene().uniform}};
    std::cout << out.dump() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "jambench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
