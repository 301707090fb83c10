#include "run/job_files.hpp"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "protocol/job_state_file.hpp"
#include "run/atomic_file.hpp"
#include "run/set_aside.hpp"

namespace jam::campaign {

JobFiles::JobFiles(const std::string& store_path) : folder_(store_path + ".jobs") {
  std::filesystem::create_directories(folder_);
}

std::filesystem::path JobFiles::checkpoint(const std::string& hash) const {
  return folder_ / (hash + ".jobstate");
}

std::filesystem::path JobFiles::result(const std::string& hash) const {
  return folder_ / (hash + ".result");
}

std::filesystem::path JobFiles::failure(const std::string& hash) const {
  return folder_ / (hash + ".failed.json");
}

std::filesystem::path JobFiles::live(const std::string& hash) const {
  return folder_ / (hash + ".live.json");
}

std::filesystem::path JobFiles::status() const {
  return folder_ / "status.json";
}

double JobFiles::earlier_wall_seconds(const std::string& hash) const {
  std::ifstream in(earlier_runs(hash));
  if (!in) {
    return 0.0;
  }
  try {
    return nlohmann::json::parse(in).at("wall_seconds").get<double>();
  } catch (const std::exception&) {
    return 0.0;  // a record cut short by a kill: only the reported wall time is affected
  }
}

void JobFiles::write_earlier_wall_seconds(const std::string& hash, double seconds) const {
  write_file_atomically(earlier_runs(hash), nlohmann::json{{"wall_seconds", seconds}}.dump() + "\n",
                        "wall-time record");
}

void JobFiles::forget_earlier_runs(const std::string& hash) const {
  std::filesystem::remove(earlier_runs(hash));
}

std::filesystem::path JobFiles::earlier_runs(const std::string& hash) const {
  return folder_ / (hash + ".runs.json");
}

std::optional<core::JobState> JobFiles::read_job_state(const std::filesystem::path& file,
                                                       const std::string& hash,
                                                       const std::string& consequence) const {
  std::string reason;
  try {
    core::JobState state = core::read_job_state_file(file.string());
    if (state.job_identity.empty() || state.job_identity == hash) {
      return state;
    }
    reason = file.string() + ": the state of another job (" + state.job_identity + ")";
  } catch (const std::runtime_error& e) {
    reason = e.what();
  }
  const std::filesystem::path aside = set_aside(file, "damaged");
  std::cerr << "jamcampaign: " << reason << "; moved to " << aside.string() << "; " << consequence
            << std::endl;
  return std::nullopt;
}

void JobFiles::write_failure(const std::string& hash, const JobFailure& failure) const {
  write_file_atomically(this->failure(hash),
                        nlohmann::json{{"reason", failure.reason},
                                       {"wall_seconds", failure.wall_seconds},
                                       {"steps", failure.steps}}
                                .dump() +
                            "\n",
                        "failure record");
}

JobFailure JobFiles::read_failure(const std::string& hash) const {
  std::ifstream in(failure(hash));
  try {
    const auto j = nlohmann::json::parse(in);
    return {j.at("reason").get<std::string>(), j.at("wall_seconds").get<double>(),
            j.at("steps").get<std::int64_t>()};
  } catch (const std::exception& e) {
    throw std::runtime_error(failure(hash).string() + ": unreadable failure record: " + e.what());
  }
}

void JobFiles::remove_all() const {
  std::filesystem::remove_all(folder_);
}

}  // namespace jam::campaign
