// Two overlapping grains of the paper's material pushed apart by the installed engine: prints
// the version and the grains' separation speed [m/s] after 200 steps (positive: they part).
#include <iostream>

#include "system/simulation.hpp"
#include "version/build_info.hpp"

int main() {
  using namespace jam::core;
  const Material material;
  Eigen::Matrix3Xd centres(3, 2);
  centres.col(0) << 0.5e-3, 0.5e-3, 0.5e-3;
  centres.col(1) << 0.5e-3 + 0.99 * material.diameter, 0.5e-3, 0.5e-3;
  Simulation simulation(Particles::at_rest(centres, material),
                        PeriodicCell(Eigen::Vector3d::Constant(1e-3)), material);
  simulation.run(200);
  const State state = simulation.save();
  const auto first = state.id[0] == 0 ? 0 : 1;
  std::cout << version_text("two_grains") << "\n"
            << state.velocity(0, 1 - first) - state.velocity(0, first) << std::endl;
  return 0;
}
