#include "export/exported_contacts.hpp"

#include "system/simulation.hpp"

namespace jam::analysis {

std::vector<core::ContactRecord> exported_contacts(const core::State& state) {
  if (state.position.cols() == 0) {
    return {};
  }
  return core::Simulation(state).contacts();
}

Eigen::Matrix3d contact_stress(const std::vector<core::ContactRecord>& contacts, double volume) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const core::ContactRecord& c : contacts) {
    sum += (c.normal_force + c.tangential_force) * c.branch.transpose();
  }
  return sum / volume;
}

}  // namespace jam::analysis
