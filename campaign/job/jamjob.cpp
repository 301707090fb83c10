/// @file
/// jamjob: runs one specimen job from its JSON description (for debugging, or one specimen).

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/usage.hpp"
#include "io/state_file.hpp"
#include "job/job_json.hpp"
#include "plan/content_hash.hpp"
#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"

namespace {

void write_rows(const std::filesystem::path& path, const std::vector<jam::core::Row>& rows) {
  std::ofstream out(path);
  out << "step,time,strain_1,strain_2,strain_3,solid_fraction,stress_xx,stress_yy,stress_zz,"
         "stress_xy,stress_xz,stress_yz,p,q,z,z4,rattler_fraction,kinetic_energy,"
         "unbalanced_force_ratio,friction,stage\n";
  out << std::setprecision(17);
  for (const auto& r : rows) {
    out << r.step << ',' << r.time << ',' << r.strain[0] << ',' << r.strain[1] << ',' << r.strain[2]
        << ',' << r.solid_fraction;
    for (double s : r.stress) {
      out << ',' << s;
    }
    out << ',' << r.pressure << ',' << r.deviatoric << ',' << r.coordination << ','
        << r.non_rattler_coordination << ',' << r.rattler_fraction << ',' << r.kinetic_energy << ','
        << r.unbalanced_force_ratio << ',' << r.friction << ',' << r.stage << '\n';
  }
}

// The content hash of a file's bytes.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return jam::campaign::content_hash(bytes);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"jamjob: run one specimen job (JSON) and write its rows, specimens and summary"};
  std::string job_path, start_path, out_dir = "jamjob-out", checkpoint_path;
  std::int64_t checkpoint_every = 1'000'000;
  app.add_option("job", job_path, "job description (JSON)")->required();
  app.add_option("--start", start_path, "start from a saved specimen (.jamstate)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (rows.csv, summary.json, NAME.jamstate)");
  app.add_option("--checkpoint", checkpoint_path,
                 "job-state file: resumed from when it exists, rewritten every --checkpoint-every "
                 "steps (the same command continues a killed job bit for bit)");
  app.add_option("--checkpoint-every", checkpoint_every, "steps between checkpoints")
      ->check(CLI::PositiveNumber);
  if (const auto status = jam::cli::parse_command_line(app, argc, argv)) {
    return *status;
  }

  // Everything that can be refused is refused here, before anything is written.
  jam::core::Job job;
  std::optional<jam::core::State> start;
  std::optional<jam::core::JobRunner> runner;
  nlohmann::json summary;
  std::string identity;  // the job's: its JSON and the specimen it starts from
  try {
    if (out_dir.empty()) {
      throw std::invalid_argument("--out: expected a folder (an empty path names none)");
    }
    if (std::filesystem::exists(out_dir) && !std::filesystem::is_directory(out_dir)) {
      throw std::invalid_argument("--out " + out_dir + ": expected a folder, not a file");
    }
    const nlohmann::json description = jam::campaign::read_job_description(job_path);
    job = jam::campaign::parse_job(description, job_path);
    if (!start_path.empty()) {
      start = jam::core::read_state_file(start_path);
    }
    identity = jam::campaign::content_hash(nlohmann::json{
        {"job", description}, {"start", start_path.empty() ? "" : file_hash(start_path)}}
                                               .dump());
    runner.emplace(job, start);  // refuses a stage list that cannot run
    if (!checkpoint_path.empty() && std::filesystem::exists(checkpoint_path)) {
      jam::core::JobState state = jam::core::read_job_state_file(checkpoint_path);
      if (!state.job_identity.empty() && state.job_identity != identity) {
        throw std::invalid_argument(checkpoint_path + ": the checkpoint of another job (job " +
                                    state.job_identity + ", not " + identity + " of " + job_path +
                                    (start_path.empty() ? "" : " from " + start_path) +
                                    "); give another --checkpoint");
      }
      runner.emplace(job, state);
      summary["resumed_from"] = checkpoint_path;
    }
  } catch (const std::exception& e) {
    std::cerr << "jamjob: " << e.what() << "\n";
    return 2;  // nothing written
  }

  summary["job"] = job_path;
  const auto begin = std::chrono::steady_clock::now();
  int status = 0;
  const auto checkpoint = [&] {
    jam::core::JobState state = runner->save();
    state.job_identity = identity;
    jam::core::write_job_state_file(checkpoint_path, std::move(state));
  };
  try {
    if (checkpoint_path.empty()) {
      runner->run_to_end();
    } else {
      while (!runner->run(checkpoint_every)) {
        checkpoint();
      }
      checkpoint();
    }
    summary["status"] = "done";
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["reason"] = e.what();
    std::cerr << "jamjob: " << e.what() << "\n";
    status = 1;
  }
  summary["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  std::filesystem::create_directories(out_dir);
  const jam::core::JobResult& result = runner->result();
  summary["steps"] = result.steps;
  for (const auto& o : result.outcomes) {
    summary["stages"].push_back({{"stage", o.stage}, {"outcome", o.outcome}, {"steps", o.steps}});
  }
  if (!result.rows.empty()) {
    summary["final"] = {{"solid_fraction", result.rows.back().solid_fraction},
                        {"p", result.rows.back().pressure},
                        {"q", result.rows.back().deviatoric}};
  }
  write_rows(std::filesystem::path(out_dir) / "rows.csv", result.rows);
  for (const auto& specimen : result.specimens) {
    const auto file = std::filesystem::path(out_dir) / (specimen.name + ".jamstate");
    jam::core::write_state_file(file.string(), specimen.state);
    summary["specimens"].push_back(file.string());
  }
  std::ofstream(std::filesystem::path(out_dir) / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary.dump() << std::endl;
  return status;
}
